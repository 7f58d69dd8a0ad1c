// Checkpoints in-process: a state written and read back continues bit for bit like the simulation that never
// stopped, and a damaged or foreign checkpoint is refused with a message naming the file.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "mps/checkpoint.hpp"
#include "mps/simulation.hpp"
#include "scene/scene.hpp"

using namespace mpsv;
namespace fs = std::filesystem;

namespace {

Scene coarseDamBreak(const std::string& courant = "0.2") {
  return loadScene(fs::path(MPSV_SOURCE_DIR) / "scenes" / "dam_break.toml",
                   {parseOverride("mps.l0=0.0146"), parseOverride("mps.courant=" + courant)});
}

void stepTo(mps::Simulation& sim, long steps) {
  while (sim.totals().steps < steps) sim.step(1e-3);
}

const fs::path kDir = fs::path(MPSV_TEST_OUTPUT) / "checkpoint_unit";

}  // namespace

TEST(Checkpoint, RestoredStateContinuesBitForBit) {
  fs::create_directories(kDir);
  const Scene scene = coarseDamBreak();
  mps::Simulation whole(scene), first(scene), second(scene);
  const auto fingerprint = mps::runFingerprint(first);
  EXPECT_EQ(fingerprint, mps::runFingerprint(second));
  stepTo(first, 120);  // into the collapse: neighbour lists reused across steps, pressures warm
  // Then to the next step after which the pressure solve keeps no multigrid hierarchy (a run stops only there).
  while (!first.resumable()) stepTo(first, first.totals().steps + 1);
  const long saved_at = first.totals().steps;
  EXPECT_LE(saved_at, 120 + 16) << "a hierarchy serves at most mps.preconditioner.amg.reuse_solves solves";
  mps::RunProgress progress;
  progress.next_row = 7;
  progress.snapshots = {{0.0, "snapshots/particles_00000.vtu"}};
  mps::writeCheckpoint(kDir / "c.bin", {fingerprint, first.saveState(), progress});
  const mps::Checkpoint read = mps::readCheckpoint(kDir / "c.bin");
  EXPECT_EQ(read.fingerprint, fingerprint);
  EXPECT_EQ(read.progress.next_row, 7);
  ASSERT_EQ(read.progress.snapshots.size(), 1u);
  EXPECT_EQ(read.progress.snapshots[0].second, "snapshots/particles_00000.vtu");
  second.restoreState(read.state);
  EXPECT_EQ(second.totals().steps, saved_at);
  EXPECT_EQ(second.neighbourBuilds(), first.neighbourBuilds());

  stepTo(whole, 240);
  stepTo(second, 240);
  const auto& a = whole.particles();
  const auto& b = second.particles();
  ASSERT_EQ(a.size(), b.size());
  EXPECT_EQ(whole.time(), second.time());
  EXPECT_EQ(a.x, b.x);
  EXPECT_EQ(a.y, b.y);
  EXPECT_EQ(a.vx, b.vx);
  EXPECT_EQ(a.vy, b.vy);
  EXPECT_EQ(a.p, b.p);
  EXPECT_EQ(whole.totals().ppe_iterations, second.totals().ppe_iterations);
}

TEST(Checkpoint, DamagedOrForeignCheckpointsAreRefused) {
  fs::create_directories(kDir);
  const Scene scene = coarseDamBreak();
  mps::Simulation sim(scene);
  stepTo(sim, 5);
  mps::writeCheckpoint(kDir / "good.bin", {mps::runFingerprint(sim), sim.saveState(), {}});
  const auto size = fs::file_size(kDir / "good.bin");
  fs::copy_file(kDir / "good.bin", kDir / "cut.bin", fs::copy_options::overwrite_existing);
  fs::resize_file(kDir / "cut.bin", size / 2);
  try {
    mps::readCheckpoint(kDir / "cut.bin");
    ADD_FAILURE() << "a truncated checkpoint was read";
  } catch (const mps::CheckpointError& e) {
    EXPECT_NE(std::string(e.what()).find("cut.bin"), std::string::npos) << e.what();
  }
  std::ofstream(kDir / "text.bin") << "not a checkpoint";
  EXPECT_THROW(mps::readCheckpoint(kDir / "text.bin"), mps::CheckpointError);
  EXPECT_THROW(mps::readCheckpoint(kDir / "missing.bin"), mps::CheckpointError);
  // Another Courant number: another run.
  mps::Simulation other(coarseDamBreak("0.1"));
  EXPECT_NE(mps::runFingerprint(other), mps::readCheckpoint(kDir / "good.bin").fingerprint);
}
