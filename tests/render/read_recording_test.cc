// The recording reader is strict: every malformed file is refused with its
// file, line and what was expected; a valid one reads back exactly; and no
// mutation of a valid file makes it crash (a small in-process fuzz).

#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <fstream>
#include <random>
#include <sstream>

#include "render/read_recording.h"
#include "render/recording_error.h"
#include "synthetic_recording.h"

namespace wiper::render {
namespace {

using test::SyntheticRun;

class ReadRecording : public ::testing::Test {
 protected:
  void SetUp() override { dir_ = run_.write(test::fresh_render_directory("reader")); }
  void TearDown() override { std::filesystem::remove_all(dir_); }

  void overwrite(const char* name, const std::string& text) { std::ofstream(dir_ / name, std::ios::binary) << text; }
  static std::string replaced(std::string text, const std::string& from, const std::string& to) {
    const size_t at = text.find(from);
    EXPECT_NE(at, std::string::npos) << from;
    if (at != std::string::npos) text.replace(at, from.size(), to);
    return text;
  }
  // The message of the RecordingError that reading raises ("" if none).
  std::string error_of_reading() {
    try {
      read_recording(dir_);
    } catch (const RecordingError& e) {
      return e.what();
    }
    return "";
  }

  SyntheticRun run_;
  std::filesystem::path dir_;
};

TEST_F(ReadRecording, ValidRecordingReadsBackExactly) {
  const Recording r = read_recording(dir_);
  EXPECT_EQ(r.meta.plant, PlantShape::kWiper);
  EXPECT_EQ(r.meta.frames, run_.frames);
  EXPECT_EQ(r.meta.ghost, "exact-planar");
  EXPECT_DOUBLE_EQ(r.meta.geometry.arm_length_m, 0.6);
  EXPECT_DOUBLE_EQ(r.meta.geometry.table_origin_y_m, -0.1);
  ASSERT_EQ(r.frames.size(), static_cast<size_t>(run_.frames));
  for (int f = 0; f < run_.frames; ++f) {
    const Frame& frame = r.frames[static_cast<size_t>(f)];
    EXPECT_EQ(frame.x_m, run_.x(f));  // 17 significant digits: exact
    EXPECT_EQ(frame.y_m, run_.y(f));
    EXPECT_EQ(frame.spin_rad, run_.spin(f));
    EXPECT_EQ(frame.arm[1], run_.arm(1, f));
    EXPECT_EQ(frame.ghost_y_m, run_.ghost_y(f));
  }
  ASSERT_EQ(r.impacts.size(), 2u);  // the measured rows are not drawn
  EXPECT_EQ(r.impacts[1].arm, 1);
  EXPECT_EQ(r.impacts[1].t_s, 0.5);
  // k from 2: nothing for the first impact, which ends no flight.
  ASSERT_EQ(r.reference_flight_s.size(), 4u);
  EXPECT_TRUE(std::isnan(r.reference_flight_s[0]));
  EXPECT_EQ(r.reference_flight_s[1], 0.40);
}

TEST_F(ReadRecording, OptionalFilesMayBeAbsentAndNanOrEmptyCellsMeanNoValue) {
  std::filesystem::remove(dir_ / "impacts.csv");
  std::filesystem::remove(dir_ / "reference.csv");
  const Recording r = read_recording(dir_);
  EXPECT_TRUE(r.impacts.empty());
  EXPECT_TRUE(r.reference_flight_s.empty());

  // A ghost that has lost its object: nan or empty ghost cells (report::CsvTable writes NaN as empty).
  std::string lines = run_.trajectory_csv();
  const size_t row = lines.find("\n5,") + 1;
  const size_t end = lines.find('\n', row);
  std::string cells = lines.substr(row, end - row);
  const size_t cut = cells.rfind(',', cells.rfind(',') - 1);
  lines.replace(row, end - row, cells.substr(0, cut) + ",nan,");
  overwrite("trajectory.csv", lines);
  const Recording lost = read_recording(dir_);
  EXPECT_FALSE(lost.frames[5].has_ghost());
  EXPECT_TRUE(lost.frames[4].has_ghost());
}

TEST_F(ReadRecording, CrlfLineEndingsAreRead) {
  std::string text = run_.trajectory_csv();
  std::string crlf;
  for (char c : text) crlf += c == '\n' ? std::string("\r\n") : std::string(1, c);
  overwrite("trajectory.csv", crlf);
  EXPECT_EQ(read_recording(dir_).frames.size(), static_cast<size_t>(run_.frames));
}

TEST_F(ReadRecording, MissingDirectoryOrJsonNamesTheFile) {
  std::filesystem::remove(dir_ / "recording.json");
  EXPECT_NE(error_of_reading().find("recording.json: cannot be read"), std::string::npos) << error_of_reading();
}

TEST_F(ReadRecording, JsonSyntaxErrorGivesItsLine) {
  overwrite("recording.json", replaced(run_.recording_json(), "\"frames\": 19,", "\"frames\": 19,,"));
  const std::string message = error_of_reading();
  EXPECT_NE(message.find("recording.json:7: not valid JSON"), std::string::npos) << message;
}

TEST_F(ReadRecording, MissingGeometryKeyIsNamed) {
  overwrite("recording.json", replaced(run_.recording_json(), "    \"arm_length_m\": 0.6,\n", ""));
  const std::string message = error_of_reading();
  EXPECT_NE(message.find("recording.json: arm_length_m: missing; expected the key \"arm_length_m\""), std::string::npos)
      << message;
}

TEST_F(ReadRecording, WrongValueGivesTheLineOfItsKeyAndTheRange) {
  overwrite("recording.json", replaced(run_.recording_json(), "\"arm_width_m\": 0.02", "\"arm_width_m\": -0.02"));
  std::string message = error_of_reading();
  EXPECT_NE(message.find("recording.json:17: arm_width_m: is -0.02; expected a number in [1e-06, 1000] m"),
            std::string::npos)
      << message;
  overwrite("recording.json", replaced(run_.recording_json(), "\"plant\": \"wiper\"", "\"plant\": \"wipr\""));
  message = error_of_reading();
  EXPECT_NE(message.find("recording.json:4: plant: is \"wipr\"; expected one of \"wiper\""), std::string::npos) << message;
  overwrite("recording.json", replaced(run_.recording_json(), "\"version\": 1", "\"version\": 2"));
  message = error_of_reading();
  EXPECT_NE(message.find("recording.json:3: version: is 2"), std::string::npos) << message;
}

TEST_F(ReadRecording, TrajectoryHeaderMustNameTheDocumentedColumns) {
  overwrite("trajectory.csv", replaced(run_.trajectory_csv(), "spin_rad", "spin"));
  std::string message = error_of_reading();
  EXPECT_NE(message.find("trajectory.csv:1: the header is \"frame,t_s"), std::string::npos) << message;
  EXPECT_NE(message.find(", without spin_rad; expected a header naming frame,t_s,x_m,y_m"), std::string::npos)
      << message;
  overwrite("trajectory.csv", replaced(run_.trajectory_csv(), "ghost_y_m", "x_m"));
  message = error_of_reading();
  EXPECT_NE(message.find("trajectory.csv:1: the header is"), std::string::npos) << message;
  EXPECT_NE(message.find(", with x_m twice"), std::string::npos) << message;
}

// Columns are found by name: a file with the columns in another order, or with
// more of them, or the impacts.csv of the first format (without the object's
// states), reads the same.
TEST_F(ReadRecording, ColumnsAreFoundByNameInAnyOrder) {
  const auto swapped = [](const std::string& text, size_t a, size_t b) {
    std::istringstream in(text);
    std::string out, line;
    while (std::getline(in, line)) {
      std::vector<std::string> cells;
      std::stringstream row(line);
      for (std::string cell; std::getline(row, cell, ',');) cells.push_back(cell);
      if (!line.empty() && line.back() == ',') cells.emplace_back();
      std::swap(cells.at(a), cells.at(b));
      for (size_t i = 0; i < cells.size(); ++i) out.append(i ? "," : "").append(cells[i]);
      out.append(",extra\n");
    }
    return out;
  };
  const Recording expected = read_recording(dir_);
  overwrite("trajectory.csv", swapped(run_.trajectory_csv(), 2, 9));   // x_m and ghost_x_m
  overwrite("impacts.csv", swapped(run_.impacts_csv(), 2, 4));         // t_s and contact_position_m
  Recording r = read_recording(dir_);
  ASSERT_EQ(r.frames.size(), expected.frames.size());
  for (size_t f = 0; f < r.frames.size(); ++f) {
    EXPECT_EQ(r.frames[f].x_m, expected.frames[f].x_m);
    EXPECT_EQ(r.frames[f].ghost_x_m, expected.frames[f].ghost_x_m);
  }
  ASSERT_EQ(r.impacts.size(), expected.impacts.size());
  for (size_t i = 0; i < r.impacts.size(); ++i) {
    EXPECT_EQ(r.impacts[i].t_s, expected.impacts[i].t_s);
    EXPECT_EQ(r.impacts[i].contact_position_m, expected.impacts[i].contact_position_m);
  }
  // The first format: the nine columns before the object's states.
  std::istringstream in(run_.impacts_csv());
  std::string first_format, line;
  while (std::getline(in, line)) {
    size_t cut = 0;
    for (int commas = 0; commas < 9; ++commas) cut = line.find(',', cut) + 1;
    first_format.append(line.substr(0, cut - 1)).append("\n");
  }
  overwrite("impacts.csv", first_format);
  r = read_recording(dir_);
  ASSERT_EQ(r.impacts.size(), expected.impacts.size());
  EXPECT_EQ(r.impacts[1].t_s, expected.impacts[1].t_s);
}

TEST_F(ReadRecording, BadNumberGivesLineAndColumn) {
  std::string text = run_.trajectory_csv();
  const size_t at = text.find("\n3,") + 1;  // line 5: the header is line 1, frame 3 line 5
  const size_t x_start = text.find(',', text.find(',', at) + 1) + 1;
  const size_t x_end = text.find(',', x_start);
  text.replace(x_start, x_end - x_start, "1.2.3");
  overwrite("trajectory.csv", text);
  const std::string message = error_of_reading();
  EXPECT_NE(message.find("trajectory.csv:5: column x_m: \"1.2.3\" is not a number; expected a finite number"),
            std::string::npos)
      << message;
}

TEST_F(ReadRecording, RowShapeOrderAndCountAreChecked) {
  overwrite("trajectory.csv", replaced(run_.trajectory_csv(), "\n2,", "\n2,0,"));
  EXPECT_NE(error_of_reading().find("trajectory.csv:4: 12 cells; expected 11 cells"), std::string::npos) << error_of_reading();
  overwrite("trajectory.csv", replaced(run_.trajectory_csv(), "\n2,", "\n7,"));
  EXPECT_NE(error_of_reading().find("trajectory.csv:4: frame 7; expected frame 2"), std::string::npos) << error_of_reading();
  std::string text = run_.trajectory_csv();
  overwrite("trajectory.csv", text.substr(0, text.rfind('\n', text.size() - 2) + 1));  // the last row dropped
  EXPECT_NE(error_of_reading().find("trajectory.csv: 18 frames; expected 19 frames, as recording.json says"),
            std::string::npos)
      << error_of_reading();
  overwrite("trajectory.csv", replaced(run_.trajectory_csv(), "\n4,", "\n\n4,"));
  EXPECT_NE(error_of_reading().find("trajectory.csv:6: an empty line"), std::string::npos) << error_of_reading();
}

TEST_F(ReadRecording, TimeMustNotGoBack) {
  std::string text = run_.trajectory_csv();
  const size_t at = text.find("\n6,") + 3;
  text.replace(at, text.find(',', at) - at, "0.01");
  overwrite("trajectory.csv", text);
  EXPECT_NE(error_of_reading().find("trajectory.csv:8: t_s goes back in time"), std::string::npos) << error_of_reading();
}

TEST_F(ReadRecording, ImpactAndReferenceRowsAreChecked) {
  overwrite("impacts.csv", replaced(run_.impacts_csv(), "true,2,0.5,1", "true,2,0.5,2"));
  EXPECT_NE(error_of_reading().find("impacts.csv:3: column arm: \"2\"; expected a whole number in [0, 1]"),
            std::string::npos)
      << error_of_reading();
  overwrite("impacts.csv", replaced(run_.impacts_csv(), "true,2,", "truth,2,"));
  EXPECT_NE(error_of_reading().find("impacts.csv:3: source \"truth\"; expected true or measured"), std::string::npos)
      << error_of_reading();
  overwrite("impacts.csv", run_.impacts_csv());
  overwrite("reference.csv", replaced(run_.reference_csv(), "\n3,", "\n5,"));
  EXPECT_NE(error_of_reading().find("reference.csv:3: k = 5; expected k = 3"), std::string::npos) << error_of_reading();
  overwrite("reference.csv", replaced(run_.reference_csv(), "\n2,", "\n0,"));
  EXPECT_NE(error_of_reading().find("reference.csv:2: column k: \"0\"; expected a whole number in [1,"), std::string::npos)
      << error_of_reading();
}

// Mutations of valid files (bytes flipped, inserted, deleted, lines cut)
// either read or are refused with a RecordingError: never a crash or another
// exception.
TEST_F(ReadRecording, MutatedFilesAreReadOrRefusedCleanly) {
  std::mt19937 random(12345);
  const std::pair<const char*, std::string> files[] = {{"recording.json", run_.recording_json()},
                                                       {"trajectory.csv", run_.trajectory_csv()},
                                                       {"impacts.csv", run_.impacts_csv()},
                                                       {"reference.csv", run_.reference_csv()}};
  std::string alphabet = "0123456789.,-+eEnaNinf\n\r\"{}[]: x";
  alphabet.push_back('\0');
  int refused = 0, read = 0;
  // WIPER_FUZZ_TRIALS=100000 for a longer search by hand; the default keeps the test fast.
  const char* trials_text = std::getenv("WIPER_FUZZ_TRIALS");
  const int trials = trials_text ? std::max(300, std::atoi(trials_text)) : 300;
  for (const auto& [name, original] : files) {
    for (int trial = 0; trial < trials; ++trial) {
      std::string text = original;
      const int edits = 1 + static_cast<int>(random() % 4);
      for (int e = 0; e < edits && !text.empty(); ++e) {
        const size_t at = random() % text.size();
        const char c = alphabet[random() % alphabet.size()];
        switch (random() % 4) {
          case 0: text[at] = c; break;
          case 1: text.insert(at, 1, c); break;
          case 2: text.erase(at, 1 + random() % 8); break;
          default: text.resize(at); break;
        }
      }
      overwrite(name, text);
      try {
        read_recording(dir_);
        ++read;
      } catch (const RecordingError& e) {
        EXPECT_NE(std::string(e.what()).find(name), std::string::npos) << e.what();
        ++refused;
      }
    }
    overwrite(name, original);
  }
  EXPECT_GT(refused, 600);  // most mutations break something
  EXPECT_GT(read, 0);       // and some (a digit changed) are still valid recordings
}

}  // namespace
}  // namespace wiper::render
