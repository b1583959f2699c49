// The probe edits `probe-set` and the panel write: each key's values as the scene format names
// them (docs/scene-format.md), refused values with their reason, and the edit over the file's probe.
#include <gtest/gtest.h>

#include <stdexcept>

#include "viewer/probe_edits.h"

namespace specula::viewer {
namespace {

std::string refusal(const std::string& key, const std::string& value) {
  ProbeEdit e;
  try {
    set_probe_field(e, key, value);
  } catch (const std::invalid_argument& error) {
    return error.what();
  }
  return "(accepted)";
}

TEST(ProbeEdits, EachKeyReadsTheSceneFormatsWords) {
  ProbeEdit e;
  set_probe_field(e, "mapping", "octahedral");
  set_probe_field(e, "size", "64");
  set_probe_field(e, "update", "time_sliced:2");
  set_probe_field(e, "parallax", "off");
  set_probe_field(e, "render", "from_cube");
  set_probe_field(e, "psnr_db", "32.5");
  EXPECT_EQ(e.mapping, envmap::Mapping::Octahedral);
  EXPECT_EQ(e.size, 64);
  EXPECT_EQ(e.update, (scene::ProbeUpdatePolicy{scene::ProbeUpdate::TimeSliced, 2}));
  EXPECT_EQ(e.parallax, false);
  EXPECT_EQ(e.render, scene::ProbeRender::FromCube);
  EXPECT_EQ(e.psnr_db, 32.5);
  const scene::EnvironmentProbe p = edited_probe({}, e);
  EXPECT_EQ(p.mapping, envmap::Mapping::Octahedral);
  EXPECT_EQ(p.size, 64);
  ASSERT_TRUE(p.quality);
  EXPECT_EQ(p.quality->psnr_db, 32.5);
  EXPECT_FALSE(p.quality->auto_mapping);
}

TEST(ProbeEdits, AutoNeedsABudgetAndNoneRemovesIt) {
  scene::EnvironmentProbe file;
  file.quality = scene::ProbeQuality{.psnr_db = 40.0};
  ProbeEdit e;
  set_probe_field(e, "mapping", "auto");
  set_probe_field(e, "size", "auto");
  const scene::EnvironmentProbe budgeted = edited_probe(file, e);
  ASSERT_TRUE(budgeted.quality);
  EXPECT_TRUE(budgeted.quality->auto_mapping);
  EXPECT_TRUE(budgeted.quality->auto_size);
  EXPECT_EQ(budgeted.quality->psnr_db, 40.0);
  set_probe_field(e, "psnr_db", "none");
  EXPECT_FALSE(edited_probe(file, e).quality);
}

TEST(ProbeEdits, RefusesWhatTheSceneFileRefuses) {
  EXPECT_EQ(refusal("size", "0"), "size takes auto or 1..4096, found '0'");
  EXPECT_EQ(refusal("size", "64x"), "size takes auto or 1..4096, found '64x'");
  EXPECT_EQ(refusal("update", "time_sliced:7"), "update takes time_sliced:N with N faces a frame in 1..6, found 'time_sliced:7'");
  EXPECT_EQ(refusal("update", "once:2"), "update takes time_sliced:N with N faces a frame in 1..6, found 'once:2'");
  EXPECT_EQ(refusal("update", "daily"), "update takes every_frame, once, time_sliced, on_change, found 'daily'");
  EXPECT_EQ(refusal("parallax", "yes"), "parallax takes on or off, found 'yes'");
  EXPECT_EQ(refusal("psnr_db", "101"), "psnr_db takes a budget in (0, 100] dB or none, found '101'");
  EXPECT_EQ(refusal("colour", "red"), "unknown probe key 'colour' (mapping, size, update, parallax, render, psnr_db)");
  ProbeEdit direct;
  set_probe_field(direct, "render", "direct");
  EXPECT_THROW(edited_probe({}, direct), std::invalid_argument);  // the file's cube
  set_probe_field(direct, "mapping", "dual-paraboloid");
  EXPECT_EQ(edited_probe({}, direct).render, scene::ProbeRender::Direct);
}

}  // namespace
}  // namespace specula::viewer
