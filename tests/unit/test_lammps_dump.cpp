// Reading LAMMPS text dumps (io/lammps_dump.hpp): dustsim's own snapshots
// read back to the precision they are written with, multi-frame files by
// frame, LAMMPS's column conventions, and every malformed input an error
// naming the file and the line.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <numbers>
#include <string>

#include "core/error.hpp"
#include "io/lammps_dump.hpp"
#include "io/snapshot_writers.hpp"
#include "support/temp_path.hpp"

namespace dustsim {
namespace {

// Three grains of two clusters, with spins, in a periodic box of 1e-4 m.
Particles three_grains() {
  Particles p;
  p.add({1e-5, 2e-5, 3e-5}, {1.0, -2.0, 0.5}, 1e-6, 2000.0, 0, {10.0, 0.0, -5.0});
  p.add({1.2e-5, 2e-5, 3e-5}, {0.0, 0.0, 0.0}, 0.8e-6, 2000.0, 1);
  p.add({5e-5, 5e-5, 5e-5}, {0.0, 3.0, 0.0}, 1e-6, 3000.0, 1);
  p.id = {4, 0, 9};
  return p;
}

void write_text(const std::string& path, const std::string& text) { std::ofstream(path) << text; }

std::string error_of(const std::string& path, long frame = -1) {
  try {
    read_lammps_dump(path, frame, 2000.0);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(LammpsDump, DustsimsOwnDumpReadsBackAsItWasWritten) {
  const test::ScratchDir dir("dump-read");
  const Particles p = three_grains();
  write_lammps_dump(dir / "s.dump", p, Box{1e-4, true}, 1234, {{0, 0, 1}, {0.1, 0.2, 0.3}});
  const GrainFile f = read_lammps_dump(dir / "s.dump", -1, 1234.0);
  ASSERT_EQ(f.particles.size(), 3u);
  EXPECT_EQ(f.metadata["step"], 1234u);
  EXPECT_EQ(f.metadata["box"], 1e-4);
  EXPECT_EQ(f.metadata["periodic"], true);
  EXPECT_EQ(f.metadata["frames"], 1u);
  for (std::size_t i = 0; i < 3; ++i) {
    EXPECT_EQ(f.particles.id[i], p.id[i]);
    EXPECT_EQ(f.particles.origin[i], p.origin[i]);
    // Positions, radius and mass are written with 9 significant digits, velocities and spins with 6.
    EXPECT_NEAR(f.particles.position[i].x, p.position[i].x, 1e-9 * p.position[i].x);
    EXPECT_NEAR(f.particles.radius[i], p.radius[i], 1e-9 * p.radius[i]);
    EXPECT_NEAR(f.particles.mass[i], p.mass[i], 2e-9 * p.mass[i]);  // from the mass column, not the density given
    EXPECT_NEAR(f.particles.velocity[i].y, p.velocity[i].y, 1e-6 * std::abs(p.velocity[i].y) + 1e-300);
    EXPECT_NEAR(f.particles.spin[i].z, p.spin[i].z, 1e-6 * std::abs(p.spin[i].z) + 1e-300);
  }
}

TEST(LammpsDump, FramesOfAMultiFrameFileAreChosenByIndex) {
  const test::ScratchDir dir("dump-frames");
  Particles p = three_grains();
  write_lammps_dump(dir / "a.dump", p, Box{1e-4, false}, 100, {{0, 0, 1}, {0, 0, 0}});
  p.position[0].x = 2e-5;
  write_lammps_dump(dir / "b.dump", p, Box{1e-4, false}, 200, {{0, 0, 1}, {0, 0, 0}});
  {
    std::ofstream out(dir / "t.dump");
    out << std::ifstream(dir / "a.dump").rdbuf() << std::ifstream(dir / "b.dump").rdbuf();
  }
  EXPECT_EQ(count_dump_frames(dir / "t.dump").count, 2u);
  EXPECT_EQ(read_lammps_dump(dir / "t.dump", 0, 2000.0).metadata["step"], 100u);
  const GrainFile last = read_lammps_dump(dir / "t.dump", -1, 2000.0);
  EXPECT_EQ(last.metadata["step"], 200u);
  EXPECT_EQ(last.metadata["periodic"], false);
  EXPECT_DOUBLE_EQ(last.particles.position[0].x, 2e-5);
  EXPECT_EQ(read_lammps_dump(dir / "t.dump", 1, 2000.0).metadata["step"], 200u);
  EXPECT_NE(error_of(dir / "t.dump", 2).find("--frame = 2: must be in [0, 2) or [-2, -1]"), std::string::npos);
  EXPECT_NE(error_of(dir / "t.dump", -3).find("--frame = -3"), std::string::npos);
}

// LAMMPS's own conventions: wrapped x y z, type for the cluster, no mass
// (the density given), a lower corner away from zero.
TEST(LammpsDump, LammpsColumnsInAnyOrderWithoutMass) {
  const test::ScratchDir dir("dump-lammps");
  write_text(dir / "l.lammpstrj",
             "ITEM: TIMESTEP\n50\nITEM: NUMBER OF ATOMS\n2\nITEM: BOX BOUNDS pp pp pp\n-1e-4 1e-4\n-1e-4 1e-4\n"
             "-1e-4 1e-4\nITEM: ATOMS radius type x y z id\n7.6e-7 1 0 0 0 1\n7.6e-7 2 1.5e-6 0 0 2\n");
  const GrainFile f = read_lammps_dump(dir / "l.lammpstrj", -1, 2000.0);
  ASSERT_EQ(f.particles.size(), 2u);
  EXPECT_EQ(f.metadata["box"], 2e-4);
  EXPECT_DOUBLE_EQ(f.particles.position[1].x, 1e-4 + 1.5e-6);  // the lower corner is the origin
  EXPECT_EQ(f.particles.origin[1], 1);
  EXPECT_EQ(f.particles.id[1], 1u);
  EXPECT_NEAR(f.particles.mass[0], 2000.0 * 4.0 / 3.0 * std::numbers::pi * std::pow(7.6e-7, 3), 1e-27);
  EXPECT_DOUBLE_EQ(f.particles.velocity[0].x, 0.0);
  // LAMMPS's per-atom integer property i_cluster names the original cluster, before type.
  write_text(dir / "i.dump",
             "ITEM: TIMESTEP\n0\nITEM: NUMBER OF ATOMS\n1\nITEM: BOX BOUNDS ff ff ff\n0 1e-4\n0 1e-4\n0 1e-4\n"
             "ITEM: ATOMS id type x y z radius i_cluster\n1 1 0 0 0 7.6e-7 3\n");
  EXPECT_EQ(read_lammps_dump(dir / "i.dump", 0, 2000.0).particles.origin[0], 3);
}

TEST(LammpsDump, MalformedDumpsAreErrorsNamingTheLine) {
  const test::ScratchDir dir("dump-bad");
  const std::string head = "ITEM: TIMESTEP\n0\nITEM: NUMBER OF ATOMS\n2\nITEM: BOX BOUNDS pp pp pp\n0 1e-4\n0 1e-4\n0 1e-4\n";
  const std::string atoms = "ITEM: ATOMS id x y z radius\n";
  const struct {
    std::string text, message;
  } cases[] = {
      {"hello\n", "no 'ITEM: TIMESTEP' line"},
      {head + "ITEM: ATOMS id x y z\n1 0 0 0\n2 1 1 1\n", "line 9: the columns lack 'radius'"},
      {head + "ITEM: ATOMS id radius\n1 1e-6\n2 1e-6\n", "the columns lack positions"},
      {head + atoms + "1 0 0 0 1e-6\n", "line 11: the file ends before atom 2 of 2"},
      {head + atoms + "1 0 0 0 1e-6\n2 0 zero 0 1e-6\n", "line 11: y 'zero' is not a finite number"},
      {head + atoms + "1 0 0 0 1e-6\n2 0 0 0 1e-6 7\n", "line 11: 6 values for 5 columns"},
      {head + atoms + "1 0 0 0 1e-6\n1 2e-6 0 0 1e-6\n", "id 1 appears twice"},
      {head + atoms + "1 0 0 0 1e-6\n2 0 0 0 -1e-6\n", "radius must be > 0"},
      {"ITEM: TIMESTEP\n0\nITEM: NUMBER OF ATOMS\n1\nITEM: BOX BOUNDS pp pp pp\n0 1e-4\n0 2e-4\n0 1e-4\n" + atoms +
           "1 0 0 0 1e-6\n",
       "dustsim's boxes are cubic"},
  };
  for (const auto& c : cases) {
    write_text(dir / "bad.dump", c.text);
    const std::string e = error_of(dir / "bad.dump");
    EXPECT_NE(e.find("dump file " + (dir / "bad.dump")), std::string::npos) << e;
    EXPECT_NE(e.find(c.message), std::string::npos) << c.message << " | " << e;
  }
}

}  // namespace
}  // namespace dustsim
