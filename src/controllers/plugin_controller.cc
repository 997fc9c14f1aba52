#include "controllers/plugin_controller.h"

#include <dlfcn.h>

#include <cstring>

#include <stdexcept>
#include <vector>

#include "controllers/plugin_abi.h"
#include "core/parameter_error.h"

namespace wiper::controllers {

namespace {

// Owns the dlopen handle: the library stays loaded while its instance lives.
struct Library {
  void* handle = nullptr;
  ~Library() {
    if (handle) dlclose(handle);
  }
};

class PluginController final : public Controller {
 public:
  PluginController(std::shared_ptr<Library> library, const wiper_controller_plugin* table,
                   void* instance)
      : library_(std::move(library)), table_(table), instance_(instance) {}
  ~PluginController() override { table_->destroy(instance_); }
  PluginController(const PluginController&) = delete;
  PluginController& operator=(const PluginController&) = delete;

  void reset(const PlantConstants& c, double t0_s) override {
    const wiper_plant_constants constants{static_cast<int>(c.kind), c.arm_count, c.g_mps2,
                                          c.restitution, c.theta_rad, c.pivot_separation_m,
                                          c.arm_length_m, {c.arm_min[0], c.arm_min[1]},
                                          {c.arm_max[0], c.arm_max[1]}, c.tick_s};
    table_->reset(instance_, &constants, t0_s);
  }
  void on_impact(const ImpactEvent& event) override {
    const wiper_impact_event e{event.t_s, event.arm};
    table_->on_impact(instance_, &e);
  }
  ArmCommand on_tick(const ArmMeasurement& arms) override {
    wiper_arm_measurement m{arms.t_s, arms.arm_count, {arms.arms[0].position, arms.arms[1].position},
                            {arms.arms[0].velocity, arms.arms[1].velocity}};
    wiper_arm_command c{};
    if (table_->on_tick(instance_, &m, &c) != 0)
      throw std::runtime_error(std::string("plugin ") + table_->name + " reported a failure");
    ArmCommand command;
    for (int i = 0; i < kMaxArms; ++i) command.arms[i] = {c.position[i], c.velocity[i], c.acceleration[i]};
    return command;
  }

 private:
  std::shared_ptr<Library> library_;
  const wiper_controller_plugin* table_;
  void* instance_;
};

[[noreturn]] void refuse(const std::string& path, const std::string& reason) {
  throw ParameterError("controller.plugin", path, "a controller plugin of ABI version " +
                       std::to_string(WIPER_CONTROLLER_ABI_VERSION), reason);
}

}  // namespace

std::unique_ptr<Controller> load_plugin_controller(
    const std::string& library_path, const std::map<std::string, std::string>& parameters) {
  auto library = std::make_shared<Library>();
  library->handle = dlopen(library_path.c_str(), RTLD_NOW | RTLD_LOCAL);
  if (!library->handle) refuse(library_path, std::string("cannot load it: ") + dlerror());
  void* symbol = dlsym(library->handle, WIPER_CONTROLLER_ENTRY);
  if (!symbol) refuse(library_path, "it does not export " WIPER_CONTROLLER_ENTRY);
  // dlsym returns an object pointer; POSIX guarantees it converts to a function.
  wiper_controller_entry_function entry;
  static_assert(sizeof entry == sizeof symbol);
  std::memcpy(&entry, &symbol, sizeof entry);
  const wiper_controller_plugin* table = entry();
  if (!table) refuse(library_path, "its entry point returned no table");
  if (table->abi_version != WIPER_CONTROLLER_ABI_VERSION)
    refuse(library_path, "it was built for ABI version " + std::to_string(table->abi_version));
  if (!table->create || !table->destroy || !table->reset || !table->on_impact || !table->on_tick)
    refuse(library_path, "its function table is incomplete");
  std::vector<wiper_parameter> list;
  for (const auto& [name, value] : parameters) list.push_back({name.c_str(), value.c_str()});
  char error[512] = {0};
  void* instance = table->create(list.data(), static_cast<int>(list.size()), error, sizeof error);
  if (!instance)
    throw ParameterError(std::string("controller.plugin ") + (table->name ? table->name : "?"),
                         library_path, "parameters the plugin accepts", error[0] ? error : "refused");
  return std::make_unique<PluginController>(std::move(library), table, instance);
}

}  // namespace wiper::controllers
