#include "controllers/plugin_library.h"

#include <dlfcn.h>

#include <cmath>
#include <cstring>
#include <vector>

#include "controllers/plugin_abi.h"
#include "core/parameter_error.h"

namespace wiper::controllers {

namespace {

constexpr int kErrorSize = 1024;

[[noreturn]] void refuse(const std::string& path, const std::string& reason) {
  throw ParameterError("controller.plugin", path,
                       "a controller plugin of ABI version " + std::to_string(WIPER_CONTROLLER_ABI_VERSION_1) +
                           " or " + std::to_string(WIPER_CONTROLLER_ABI_VERSION),
                       reason);
}

wiper_plant_constants to_c(const PlantConstants& c) {
  return {static_cast<int>(c.kind), c.arm_count, c.g_mps2, c.restitution, c.theta_rad, c.pivot_separation_m,
          c.arm_length_m, {c.arm_min[0], c.arm_min[1]}, {c.arm_max[0], c.arm_max[1]}, c.tick_s};
}

wiper_arm_measurement to_c(const ArmMeasurement& arms) {
  return {arms.t_s, arms.arm_count, {arms.arms[0].position, arms.arms[1].position},
          {arms.arms[0].velocity, arms.arms[1].velocity}};
}

ArmCommand from_c(const wiper_arm_command& c) {
  ArmCommand command;
  for (int i = 0; i < kMaxArms; ++i) command.arms[i] = {c.position[i], c.velocity[i], c.acceleration[i]};
  return command;
}

// The plugin's own words, or a stand-in when it wrote none.
std::string reason_of(const char* error) { return error[0] ? std::string(error) : "it gave no reason"; }

class PluginV1 final : public Controller {
 public:
  PluginV1(std::shared_ptr<PluginLibrary> library, const wiper_controller_plugin* table, void* instance)
      : library_(std::move(library)), table_(table), instance_(instance) {}
  ~PluginV1() override { table_->destroy(instance_); }
  PluginV1(const PluginV1&) = delete;
  PluginV1& operator=(const PluginV1&) = delete;

  void reset(const PlantConstants& constants, double t0_s) override {
    const wiper_plant_constants c = to_c(constants);
    table_->reset(instance_, &c, t0_s);
  }
  void on_impact(const ImpactEvent& event) override {
    const wiper_impact_event e{event.t_s, event.arm};
    table_->on_impact(instance_, &e);
  }
  ArmCommand on_tick(const ArmMeasurement& arms) override {
    const wiper_arm_measurement m = to_c(arms);
    wiper_arm_command c{};
    if (table_->on_tick(instance_, &m, &c) != 0)
      throw PluginCallFailure(std::string("plugin ") + table_->name + " reported a failure", "it reported a failure");
    return from_c(c);
  }

 private:
  std::shared_ptr<PluginLibrary> library_;
  const wiper_controller_plugin* table_;
  void* instance_;
};

class PluginV2 final : public Controller {
 public:
  PluginV2(std::shared_ptr<PluginLibrary> library, const wiper_controller_plugin_v2* table, void* instance)
      : library_(std::move(library)), table_(table), instance_(instance) {}
  ~PluginV2() override { table_->destroy(instance_); }
  PluginV2(const PluginV2&) = delete;
  PluginV2& operator=(const PluginV2&) = delete;

  void reset(const PlantConstants& constants, double t0_s) override {
    const wiper_plant_constants c = to_c(constants);
    check("reset", table_->reset(instance_, &c, t0_s, clear(), kErrorSize));
  }
  void on_impact(const ImpactEvent& event) override {
    const wiper_impact_event e{event.t_s, event.arm};
    check("on_impact", table_->on_impact(instance_, &e, clear(), kErrorSize));
  }
  ArmCommand on_tick(const ArmMeasurement& arms) override {
    const wiper_arm_measurement m = to_c(arms);
    wiper_arm_command c{};
    check("on_tick", table_->on_tick(instance_, &m, &c, clear(), kErrorSize));
    return from_c(c);
  }

 private:
  std::shared_ptr<PluginLibrary> library_;
  const wiper_controller_plugin_v2* table_;
  void* instance_;
  char error_[kErrorSize] = {0};

  char* clear() {
    error_[0] = '\0';
    return error_;
  }
  void check(const char* call, int status) {
    if (status == 0) return;
    error_[kErrorSize - 1] = '\0';
    const std::string reason = reason_of(error_);
    throw PluginCallFailure("plugin " + library_->description().name + " failed in " + call + ": " + reason, reason);
  }
};

// A string of the table that must be there ("" allowed).
std::string text_of(const char* text, const std::string& path, const std::string& entry) {
  if (!text) refuse(path, entry + " is a NULL pointer");
  return text;
}

PluginDescription describe_v2(const wiper_controller_plugin_v2& table, const std::string& path) {
  // The fields up to on_tick are version 2's: a table built for it holds them all.
  if (table.struct_size < sizeof(wiper_controller_plugin_v2))
    refuse(path, "its table is " + std::to_string(table.struct_size) + " bytes, smaller than ABI 2's " +
                     std::to_string(sizeof(wiper_controller_plugin_v2)));
  if (!table.create || !table.destroy || !table.reset || !table.on_impact || !table.on_tick)
    refuse(path, "its function table is incomplete (a NULL function)");
  PluginDescription description;
  description.abi_version = 2;
  description.name = text_of(table.name, path, "its name");
  if (description.name.empty()) refuse(path, "its name is empty");
  constexpr unsigned int kKnownPlants = WIPER_PLANT_BIT(WIPER_PLANT_BALL) | WIPER_PLANT_BIT(WIPER_PLANT_SQUARE_WEDGE) |
                                        WIPER_PLANT_BIT(WIPER_PLANT_WIPER);
  if (table.plants & ~kKnownPlants) refuse(path, "its plants name unknown plants (bits " + std::to_string(table.plants) + ")");
  for (unsigned int kind = 0; kind < 3; ++kind)
    if (table.plants & WIPER_PLANT_BIT(kind)) description.plants.push_back(static_cast<PlantKind>(kind));
  if (table.parameter_count < 0) refuse(path, "its parameter_count is negative");
  if (table.parameter_count > 0 && !table.parameters)
    refuse(path, "its parameter table is a NULL pointer for " + std::to_string(table.parameter_count) + " parameters");
  if (table.parameter_count > 0 && table.parameter_spec_size != sizeof(wiper_parameter_spec))
    refuse(path, "its parameter entries are " + std::to_string(table.parameter_spec_size) + " bytes, not ABI 2's " +
                     std::to_string(sizeof(wiper_parameter_spec)));
  for (int i = 0; i < table.parameter_count; ++i) {
    const wiper_parameter_spec& entry = table.parameters[i];
    const std::string where = "parameter " + std::to_string(i);
    ParameterSpec spec;
    spec.name = text_of(entry.name, path, where + "'s name");
    const std::string named = where + (spec.name.empty() ? "" : " (" + spec.name + ")");
    spec.unit = text_of(entry.unit, path, named + "'s unit");
    spec.description = text_of(entry.description, path, named + "'s description");
    spec.default_value = entry.default_value;
    spec.min = entry.min;
    spec.max = entry.max;
    description.parameters.push_back(std::move(spec));
  }
  check_parameter_table(description.parameters, "controller.plugin", path);
  return description;
}

}  // namespace

struct PluginLibrary::Table {
  static const wiper_controller_plugin* v1(const void* table) { return static_cast<const wiper_controller_plugin*>(table); }
  static const wiper_controller_plugin_v2* v2(const void* table) {
    return static_cast<const wiper_controller_plugin_v2*>(table);
  }
};

std::shared_ptr<PluginLibrary> PluginLibrary::open(const std::string& path) {
  std::shared_ptr<PluginLibrary> library(new PluginLibrary(path));
  library->handle_ = dlopen(path.c_str(), RTLD_NOW | RTLD_LOCAL);
  if (!library->handle_) refuse(path, std::string("cannot load it: ") + dlerror());
  void* symbol = dlsym(library->handle_, WIPER_CONTROLLER_ENTRY);
  if (!symbol) refuse(path, "it does not export " WIPER_CONTROLLER_ENTRY);
  // dlsym returns an object pointer; POSIX guarantees it converts to a function.
  wiper_controller_entry_function entry;
  static_assert(sizeof entry == sizeof symbol);
  std::memcpy(&entry, &symbol, sizeof entry);
  library->table_ = entry();
  if (!library->table_) refuse(path, "its entry point returned no table");
  // Both versions' tables start with the version number.
  int version = 0;
  std::memcpy(&version, library->table_, sizeof version);
  PluginDescription& description = library->description_;
  if (version == WIPER_CONTROLLER_ABI_VERSION) {
    description = describe_v2(*Table::v2(library->table_), path);
  } else if (version == WIPER_CONTROLLER_ABI_VERSION_1) {
    const wiper_controller_plugin& table = *Table::v1(library->table_);
    if (!table.create || !table.destroy || !table.reset || !table.on_impact || !table.on_tick)
      refuse(path, "its function table is incomplete");
    description.abi_version = 1;
    description.name = table.name ? table.name : "";
  } else {
    refuse(path, "it was built for ABI version " + std::to_string(version));
  }
  return library;
}

PluginLibrary::~PluginLibrary() {
  if (handle_) dlclose(handle_);
}

std::unique_ptr<Controller> PluginLibrary::create(const std::map<std::string, std::string>& parameters) {
  char error[kErrorSize] = {0};
  if (description_.abi_version == WIPER_CONTROLLER_ABI_VERSION_1) {
    const wiper_controller_plugin* table = Table::v1(table_);
    std::vector<wiper_parameter> list;
    for (const auto& [name, value] : parameters) list.push_back({name.c_str(), value.c_str()});
    void* instance = table->create(list.data(), static_cast<int>(list.size()), error, kErrorSize);
    error[kErrorSize - 1] = '\0';
    if (!instance)
      throw ParameterError("controller.plugin " + (description_.name.empty() ? "?" : description_.name), path_,
                           "parameters the plugin accepts", error[0] ? error : "refused");
    return std::make_unique<PluginV1>(shared_from_this(), table, instance);
  }
  const wiper_controller_plugin_v2* table = Table::v2(table_);
  const ParameterValues values = validate_parameters(description_.name, description_.parameters, parameters);
  std::vector<double> numbers;
  for (const ParameterSpec& spec : description_.parameters) numbers.push_back(values.number(spec.name));
  void* instance = table->create(numbers.data(), static_cast<int>(numbers.size()), error, kErrorSize);
  error[kErrorSize - 1] = '\0';
  if (!instance)
    throw ParameterError("controller.plugin " + description_.name, path_, "parameters the plugin accepts",
                         reason_of(error));
  return std::make_unique<PluginV2>(shared_from_this(), table, instance);
}

}  // namespace wiper::controllers
