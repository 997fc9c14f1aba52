// The sealed barrier: a plugin run in its plugin host (isolation: process)
// cannot find what the scenario knows, because the host is a separate
// executable whose process holds only what the protocol sends it. The probe
// plugin (tests/plugins/barrier_probe_plugin.cc) searches its environment,
// its command line and every readable mapping of its memory for a marker in
// the scenario's description and for the digits of the true restitution,
// written as 0.7000000000000000000001234567 (a double reads it as 0.7: the
// digits survive only as the scenario's text). Run in process, the same probe
// finds both in the program's memory: the search works, so its "none" means
// none.
#include <gtest/gtest.h>

#include <fstream>
#include <cstdio>
#include <string>

#include "run_wiper.h"

namespace wiper::test {
namespace {

struct Found {
  long description = -1, restitution = -1, mappings = 0;
  std::string descriptors;
};

// The probe's report in the program's stderr (the host's stderr is the program's).
Found probe_report(const std::string& err) {
  Found found;
  const std::size_t at = err.find("barrier-probe: ");
  if (at == std::string::npos) return found;
  const std::string line = err.substr(at, err.find('\n', at) - at);
  unsigned long long bytes = 0;
  if (std::sscanf(line.c_str(), "barrier-probe: description %ld restitution %ld (%ld mappings, %llu bytes read)",
                  &found.description, &found.restitution, &found.mappings, &bytes) != 4)
    return Found{};
  const std::size_t fds = line.find(" fds: ");
  if (fds != std::string::npos) found.descriptors = line.substr(fds + 6);
  return found;
}

Found run_probe(const std::string& isolation) {
  const auto dir = fresh_directory("sealed-barrier-" + isolation);
  std::filesystem::create_directories(dir);
  const auto file = dir / "scenario.yaml";
  std::ofstream(file) << "name: sealed-barrier\n"
                      << "description: \"a probe looks for SEALED-BARRIER-MARKER-description-q7v\"\n"
                      << "plant: {kind: wiper, backend: exact-planar, theta_deg: 40,\n"
                      << "        restitution: 0.7000000000000000000001234567}\n"
                      << "controller:\n  plugin: " << WIPER_BARRIER_PROBE_PLUGIN << "\n"
                      << "  isolation: " << isolation << "\n"
                      << "initial: {throw: {position_m: [0.05, 0.45]}}\n"
                      << "stop: {duration_s: 0.05}\n"
                      << "output: {write: [summary]}\n";
  const CommandResult result = run_wiper("run " + file.string() + " --out " + (dir / "out").string());
  EXPECT_EQ(result.exit_code, 0) << result.out << result.err;
  std::filesystem::remove_all(dir);
  const Found found = probe_report(result.err);
  EXPECT_GE(found.description, 0) << "no report from the probe: " << result.err;
  return found;
}

TEST(SealedBarrier, APluginInItsHostFindsNothingOfTheScenario) {
  const Found found = run_probe("process");
  EXPECT_EQ(found.description, 0);
  EXPECT_EQ(found.restitution, 0);
  EXPECT_GT(found.mappings, 5);  // it did search: the host's own code, stack, heap
  // stdin, stdout, stderr and the socket: nothing of the program's leaks into the exec.
  EXPECT_EQ(found.descriptors, "0 1 2 3");
}

TEST(SealedBarrier, TheSameProbeInProcessFindsBoth) {
  const Found found = run_probe("in-process");
  EXPECT_GT(found.description, 0);
  EXPECT_GT(found.restitution, 0);
}

}  // namespace
}  // namespace wiper::test
