#include "scenario/tree.h"

#include <yaml-cpp/eventhandler.h>
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cctype>
#include <optional>
#include <sstream>

namespace wiper::scenario {

const MapEntry* Node::entry(std::string_view key) const {
  for (const MapEntry& e : entries)
    if (e.key == key) return &e;
  return nullptr;
}

MapEntry* Node::entry(std::string_view key) {
  for (MapEntry& e : entries)
    if (e.key == key) return &e;
  return nullptr;
}

const char* describe(Node::Kind kind) {
  switch (kind) {
    case Node::Kind::kNull: return "nothing";
    case Node::Kind::kScalar: return "a scalar";
    case Node::Kind::kSequence: return "a sequence";
    case Node::Kind::kMap: return "a map";
  }
  return "?";
}

std::string join_key(const std::string& parent, const std::string& key) {
  return parent.empty() ? key : parent + "." + key;
}

namespace {

struct Converter {
  std::string source;
  bool has_lines;

  // yaml-cpp's marks are 0-based; users count from 1.
  SourceLocation at(const YAML::Mark& mark) const {
    if (!has_lines || mark.line < 0) return {source, 0, 0};
    return {source, mark.line + 1, mark.column + 1};
  }

  Node convert(const YAML::Node& yaml, const std::string& path) const {
    Node node;
    node.where = at(yaml.Mark());
    switch (yaml.Type()) {
      case YAML::NodeType::Undefined:
      case YAML::NodeType::Null: node.kind = Node::Kind::kNull; break;
      case YAML::NodeType::Scalar:
        node.kind = Node::Kind::kScalar;
        node.scalar = yaml.Scalar();
        node.quoted = yaml.Tag() == "!";  // yaml-cpp tags quoted scalars "!", plain ones "?"
        break;
      case YAML::NodeType::Sequence:
        node.kind = Node::Kind::kSequence;
        for (std::size_t i = 0; i < yaml.size(); ++i)
          node.items.push_back(convert(yaml[i], path + "[" + std::to_string(i) + "]"));
        break;
      case YAML::NodeType::Map: convert_map(yaml, path, node); break;
    }
    return node;
  }

  void convert_map(const YAML::Node& yaml, const std::string& path, Node& node) const {
    node.kind = Node::Kind::kMap;
    for (auto it = yaml.begin(); it != yaml.end(); ++it) {
      const SourceLocation key_where = at(it->first.Mark());
      if (!it->first.IsScalar())
        throw ScenarioError(key_where, path, std::string("a key that is ") +
                            describe(it->first.IsMap() ? Node::Kind::kMap : Node::Kind::kSequence),
                            "key names that are plain text");
      const std::string key = it->first.Scalar();
      const std::string key_path = join_key(path, key);
      if (const MapEntry* first = node.entry(key))
        throw ScenarioError(key_where, key_path, "duplicate key",
                            "each key once per map (first given at line " +
                                std::to_string(first->key_where.line) + ")");
      MapEntry entry{key, key_where, convert(it->second, key_path)};
      // yaml-cpp marks an empty value at the next token, often the next line:
      // the key is where the user looks.
      if (entry.value.is_null()) entry.value.where = key_where;
      node.entries.push_back(std::move(entry));
    }
  }
};

// Where a document's first node starts. yaml-cpp 0.7's LoadAll never returns
// on some invalid texts (a ',' where a node should begin, jbeder/yaml-cpp#1040):
// its parser then yields endless empty documents without moving. So the
// documents are counted here, with its event parser, before anything is built.
struct DocumentStarts : YAML::EventHandler {
  std::optional<YAML::Mark> first_node;
  void note(const YAML::Mark& mark) {
    if (!first_node) first_node = mark;
  }
  void OnDocumentStart(const YAML::Mark&) override {}
  void OnDocumentEnd() override {}
  void OnNull(const YAML::Mark& mark, YAML::anchor_t) override { note(mark); }
  void OnAlias(const YAML::Mark& mark, YAML::anchor_t) override { note(mark); }
  void OnScalar(const YAML::Mark& mark, const std::string&, YAML::anchor_t, const std::string&) override {
    note(mark);
  }
  void OnSequenceStart(const YAML::Mark& mark, const std::string&, YAML::anchor_t,
                       YAML::EmitterStyle::value) override {
    note(mark);
  }
  void OnSequenceEnd() override {}
  void OnMapStart(const YAML::Mark& mark, const std::string&, YAML::anchor_t, YAML::EmitterStyle::value) override {
    note(mark);
  }
  void OnMapEnd() override {}
};

// Throws (YAML::Exception, ScenarioError) unless `text` holds at most one
// document. A document that starts no further on than the one before is the
// stuck parser: the text is not valid YAML there. Three documents are read so
// that a stuck second one is told from a real second document.
void check_one_document(const std::string& text, const Converter& converter) {
  std::istringstream stream(text);
  YAML::Parser parser(stream);
  std::vector<YAML::Mark> starts;
  while (starts.size() < 3) {
    DocumentStarts document;
    if (!parser.HandleNextDocument(document)) break;
    const YAML::Mark at = document.first_node.value_or(YAML::Mark());
    if (!starts.empty() && at.pos <= starts.back().pos) {
      const std::size_t pos = static_cast<std::size_t>(std::max(at.pos, 0));
      const bool shown = pos < text.size() && std::isgraph(static_cast<unsigned char>(text[pos]));
      throw ScenarioError(converter.at(at), "",
                          shown ? std::string("not valid YAML: unexpected '").append(1, text[pos]).append("'")
                                : std::string("not valid YAML: the parser is stuck here"),
                          "a YAML text file (docs/scenarios.md)");
    }
    starts.push_back(at);
  }
  if (starts.size() > 1)
    throw ScenarioError(converter.at(starts[1]), "", "a second YAML document", "one scenario (one document) per file");
}

}  // namespace

Node parse_yaml(const std::string& text, const std::string& source, bool has_lines) {
  const Converter converter{source, has_lines};
  if (text.find('\0') != std::string::npos)
    throw ScenarioError(converter.at(YAML::Mark()), "", "not a YAML file (it holds binary data)",
                        "a YAML text file (docs/scenarios.md)");
  YAML::Node document;
  try {
    check_one_document(text, converter);
    document = YAML::Load(text);
  } catch (const YAML::Exception& error) {
    throw ScenarioError(converter.at(error.mark), "", "not valid YAML: " + error.msg,
                        "a YAML text file (docs/scenarios.md)");
  }
  if (document.IsNull() && document.Mark().line < 0) {  // no document at all: an empty text
    Node empty;
    empty.where = converter.at(YAML::Mark());
    return empty;
  }
  return converter.convert(document, "");
}

void merge_into(Node& base, const Node& over) {
  if (base.kind != Node::Kind::kMap || over.kind != Node::Kind::kMap) {
    base = over;
    return;
  }
  for (const MapEntry& entry : over.entries) {
    MapEntry* existing = base.entry(entry.key);
    if (entry.value.is_null()) {
      if (existing)
        base.entries.erase(base.entries.begin() + (existing - base.entries.data()));
      continue;
    }
    if (existing) {
      merge_into(existing->value, entry.value);
      existing->key_where = entry.key_where;
    } else {
      base.entries.push_back(entry);
    }
  }
  // The overriding map has the last word: a missing key is reported there.
  base.where = over.where;
}

}  // namespace wiper::scenario
