// Checkpoint files (exact round trip, corruption detected) and the health guards.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>

#include "core/error.hpp"
#include "support/temp_path.hpp"
#include "core/interrupt.hpp"
#include "engine/guards.hpp"
#include "io/checkpoint.hpp"
#include "support/grain_systems.hpp"

namespace dustsim {
namespace {

using test::temp_path;

Simulation clump_sim() {
  const ModelSettings s;
  return Simulation(test::random_clump(silica(), 64, {5e-5, 5e-5, 5e-5}, 1.0, 1e5), Box{1e-4},
                    ContactModel(silica(), s), {0.1e-6, 1});
}

TEST(Checkpoint, RoundTripContinuesBitForBit) {
  Simulation a = clump_sim();
  a.run(137);
  Checkpoint c;
  c.metadata = {{"step", a.steps()}, {"density", 2000.0}, {"box", 1e-4}};
  c.particles = a.particles();
  c.reference_positions = a.neighbors().reference_positions();
  const std::string path = temp_path("roundtrip.ckpt");
  write_checkpoint(path, c);
  Checkpoint back = read_checkpoint(path);
  const ModelSettings s;
  Simulation b(std::move(back.particles), Box{1e-4}, ContactModel(silica(), s), {0.1e-6, 1},
               Simulation::Restart{back.metadata["step"].get<std::uint64_t>(), back.reference_positions});
  a.run(300);
  b.run(300);
  ASSERT_EQ(b.steps(), a.steps());
  for (std::size_t i = 0; i < a.particles().size(); ++i) {
    ASSERT_EQ(a.particles().position[i], b.particles().position[i]) << i;
    ASSERT_EQ(a.particles().velocity[i], b.particles().velocity[i]) << i;
    ASSERT_EQ(a.particles().spin[i], b.particles().spin[i]) << i;
  }
  std::filesystem::remove(path);
}

TEST(Checkpoint, CorruptionAndTruncationAreInputErrors) {
  Simulation a = clump_sim();
  Checkpoint c;
  c.metadata = {{"step", 0}, {"density", 2000.0}, {"box", 1e-4}};
  c.particles = a.particles();
  c.reference_positions = a.neighbors().reference_positions();
  const std::string path = temp_path("corrupt.ckpt");
  write_checkpoint(path, c);
  std::string bytes;
  {
    std::ifstream in(path, std::ios::binary);
    bytes.assign(std::istreambuf_iterator<char>(in), {});
  }
  auto expect_error = [&](const std::string& content, const char* message) {
    std::ofstream(path, std::ios::binary | std::ios::trunc) << content;
    try {
      read_checkpoint(path);
      ADD_FAILURE() << "no error: " << message;
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find(message), std::string::npos) << e.what();
    }
  };
  std::string flipped = bytes;
  flipped[bytes.size() / 2] ^= 0x10;
  expect_error(flipped, "checksum mismatch");
  expect_error(bytes.substr(0, bytes.size() - 100), "truncated");
  expect_error(bytes + "x", "size does not match");
  expect_error("DUSTCKP9" + bytes.substr(8), "wrong magic");
  expect_error("", "wrong magic");
  std::filesystem::remove(path);
}

// check_health's message for this state, or "no error".
std::string guard_message(const Simulation& s, double total, double kinetic) {
  try {
    check_health(s, total, kinetic);
  } catch (const SimulationError& err) {
    return std::string(err.what());
  }
  return std::string("no error");
}

TEST(Guards, HealthyRunPasses) {
  Simulation sim = clump_sim();
  const Energies e = sim.energies();
  sim.run(200);
  EXPECT_NO_THROW(check_health(sim, e.total(), e.translational + e.rotational));
}

TEST(Guards, NonFiniteValuesAreCaughtWithTheGrain) {
  Simulation sim = clump_sim();
  const Energies e = sim.energies();
  sim.particles().velocity[17].y = NAN;
  // Grains are reported by their id (indices change when the engine sorts them).
  const std::uint32_t id = sim.particles().id[17];
  try {
    check_health(sim, e.total(), e.translational);
    FAIL() << "no error";
  } catch (const SimulationError& err) {
    EXPECT_NE(std::string(err.what()).find("grain " + std::to_string(id) + " has non-finite values"),
              std::string::npos)
        << err.what();
  }
}

TEST(Guards, ExcessiveOverlapAndEnergyGrowthAreCaught) {
  Simulation sim = clump_sim();
  const Energies e = sim.energies();
  sim.particles().position[1] = sim.particles().position[0] + Vec3{0.5e-6, 0, 0};  // 1 R overlap
  sim.refresh();
  // The deep overlap also stores energy, so the energy guard alone would stop
  // this state too: the message says which guard did.
  const std::string overlap = guard_message(sim, e.total(), e.translational);
  EXPECT_NE(overlap.find("overlap by"), std::string::npos) << overlap;
  EXPECT_NE(overlap.find("beyond the physical bound"), std::string::npos) << overlap;
  Simulation fast = clump_sim();
  for (auto& v : fast.particles().velocity) v *= 2.0;  // 4x the kinetic energy from nowhere
  const std::string energy = guard_message(fast, e.total(), e.translational + e.rotational);
  EXPECT_NE(energy.find("total energy"), std::string::npos) << energy;
  EXPECT_EQ(energy.find("overlap by"), std::string::npos) << energy;
  // Neither state is a large step or a coarse box: the message says so.
  EXPECT_NE(overlap.find("neither is the cause; look at the input"), std::string::npos) << overlap;
}

// The message names the likely cause it can see: a step that moves the
// fastest grain more than 1 % of its radius, or a box whose far side resolves
// positions coarser than 1e-6 of it.
TEST(Guards, TheMessageNamesTheLikelyCause) {
  Simulation fast = clump_sim();
  const Energies e = fast.energies();
  // 1e4 m/s at the clump's time step moves a grain far more than 1 % of R per step.
  fast.particles().velocity[3] = Vec3{1e4, 0, 0};
  const std::string step = guard_message(fast, e.total(), e.translational + e.rotational);
  EXPECT_NE(step.find("likely a time step too large for this speed"), std::string::npos) << step;
  EXPECT_NE(step.find("the fastest grain, at 1e+04 m/s"), std::string::npos) << step;
}

}  // namespace
}  // namespace dustsim
