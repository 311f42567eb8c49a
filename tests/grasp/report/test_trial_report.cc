// Trial reports and campaign summaries (render/report/): composed off-screen from a trial
// directory. The trial is the SDH closing on a cylinder, simulated by a real engine when one is
// built in (a synthetic recording with tactile blobs otherwise). Needs a GL context.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <set>
#include <thread>

#include <nlohmann/json.hpp>

#include "core/common/error.h"
#include "core/physics/physics_engine.h"
#include "core/sim/recording.h"
#include "render/png_io.h"
#include "render/report/axis_ticks.h"
#include "render/report/campaign_summary.h"
#include "render/report/colormap.h"
#include "render/report/trial_report.h"
#include "tests/core/sim/sim_fixtures.h"

namespace graspsim::render::report {
namespace {

namespace fs = std::filesystem;
using json = nlohmann::json;

// Parked in a corner of the table while the hand opens, then moved under it.
const char* kCan =
    "<body name='can' kind='rigid' material='aluminum' density='800' pos='0.2 0.2 0.06'>"
    "<geom type='cylinder' radius='0.033' length='0.12' color='0.85 0.3 0.1'/></body>";

void writeJson(const fs::path& path, const json& j) { std::ofstream(path) << j.dump(2) << "\n"; }

// Pads that touch the object close on it over 0.2 s after first touch: a blob per pad.
void writeSyntheticRecording(const fs::path& path, SceneModelPtr model, const json& meta) {
  TactileSystem tactile(*model);
  RecordingWriter rec(path.string(), *model, &tactile, 0.005, "synthetic", meta);
  const SimState s = makeInitialState(*model);
  for (int k = 0; k <= 300; ++k) {
    RecordedFrame f;
    f.time = 0.005 * k;
    for (const auto& b : model->bodies) f.X_WB.push_back(s.X_WF[b.frame]);
    f.q = s.q, f.qd = s.qd, f.tau = s.tau;
    for (size_t p = 0; p < tactile.arrays().size(); ++p) {
      const auto& prm = std::get<TactileParams>(model->sensors[tactile.arrays()[p].sensor()].params);
      const double load = std::clamp((f.time - 0.6) / 0.2, 0.0, 1.0) * (p % 2 ? 0.6 : 1.0);
      std::vector<float> cells(prm.rows * prm.cols);
      double force = 0;
      for (int i = 0; i < prm.rows; ++i)
        for (int j = 0; j < prm.cols; ++j) {
          const double r2 = std::pow(i - 0.6 * prm.rows, 2) + std::pow(j - 2.5, 2);
          cells[i * prm.cols + j] = float(load * 60e3 * std::exp(-r2 / 4));
          force += cells[i * prm.cols + j] * prm.pitch_x * prm.pitch_y;
        }
      f.tactile.push_back(cells);
      f.tactile_force.push_back(force);
    }
    rec.write(f);
  }
}

// The SDH opens to the planner's pre-shape, the can is put under it, and the fingers close on it
// (proximal -0.7 -> 0.5 rad, distal 0.7 -> 1.3 rad, as the planner's closing does); recorded from
// the moment the can is in place.
void simulateGrasp(SceneModelPtr model, const std::string& engine, const fs::path& path, const json& meta) {
  const SceneModel& m = *model;
  testing::ControlledRun run(model, engine);
  auto set = [&](double proximal, double distal) {
    run.pd.setReference(m.joint("sdh_knuckle"), kPi / 3);
    for (const char* f : {"f1", "f2", "thumb"}) {
      run.pd.setReference(m.joint(std::string("sdh_") + f + "_proximal_joint"), proximal);
      run.pd.setReference(m.joint(std::string("sdh_") + f + "_distal_joint"), distal);
    }
  };
  ASSERT_TRUE(run.run(0.45, [&] { set(-0.7, 0.7); })) << run.sim.failure()->message;
  const int can = m.body("can");
  BodyState s = run.sim.bodyStates()[can];
  s.X_WB = makePose(Vec3(0.005, 0, 0.06));
  s.V_WB = Twist{};
  run.sim.setBodyState(can, s);
  RecordingWriter rec(path.string(), m, &run.tactile, run.sim.dt(), engine, meta);
  long k = 0;
  run.run(1.5, [&] {
    if (run.sim.time() > 0.55) set(0.5, 1.3);
    if (k++ % 5 == 0) rec.write(run.sim, &run.tactile);
  });
}

// The trial directory every report test reads: scene.xml, recording.gsrec, result.json.
struct CylinderTrial {
  fs::path dir;
  std::string engine;
  CylinderTrial() {
    dir = fs::temp_directory_path() / ("graspsim_report_" + std::to_string(::getpid()));
    fs::create_directories(dir);
    const fs::path scene = dir / "scene.xml";
    std::ofstream(scene) << testing::handScene(kCan);
    SceneModelPtr model = loadScene(scene.string());
    const auto engines = availableEngines();
    engine = engines.empty() ? "synthetic"
                             : (std::count(engines.begin(), engines.end(), "bullet") ? "bullet" : engines.front());
    const json meta = {{"scene_file", scene.string()}, {"object", {{"name", "can"}}}, {"trial", "cylinder-0"}};
    if (engines.empty()) {
      writeSyntheticRecording(dir / "recording.gsrec", model, meta);
    } else {
      simulateGrasp(model, engine, dir / "recording.gsrec", meta);
    }
    writeJson(dir / "result.json", {{"trial", "cylinder-0"}, {"object", "can"}, {"support", 0}, {"case", 1},
                                    {"engine", engine}, {"seed", 7}});
  }
  ~CylinderTrial() { fs::remove_all(dir); }
};

const CylinderTrial& trial() {
  static const CylinderTrial t;
  return t;
}

bool uniform(const ImageRGB8& image, const PixelRect& r) {
  const Rgb8 first = image.at(r.x, r.y);
  for (int v = r.y; v < r.bottom(); ++v)
    for (int u = r.x; u < r.right(); ++u)
      if (image.at(u, v) != first) return false;
  return true;
}

// Saved for people to look at (tests/render/CMakeLists.txt: GRASPSIM_RENDER_ARTIFACT_DIR).
void keep(const ImageRGB8& image, const std::string& name) {
  writePng(std::string(GRASPSIM_RENDER_ARTIFACT_DIR) + "/" + name, image);
}

TEST(TrialReport, FromSdhCylinderRecordingHasDocumentedSizeAndLitTactilePads) {
  const TrialReport report = buildTrialReport(trial().dir.string());
  keep(report.image, "trial_report_cylinder.png");
  ASSERT_EQ(report.image.width, kTrialReportWidth);
  ASSERT_EQ(report.image.height, kTrialReportHeight);
  const TrialReportLayout& l = report.layout;
  ASSERT_FALSE(l.tactile_instants.empty()) << "no instant shown";
  ASSERT_EQ(l.tactile_cells.size(), l.tactile_instants.size());
  // At the grasp instant every finger presses the can: its pads' heatmaps must show a pattern.
  const auto grasp = std::find_if(l.tactile_instants.begin(), l.tactile_instants.end(),
                                  [](const std::string& s) { return s.rfind("grasp", 0) == 0; });
  ASSERT_NE(grasp, l.tactile_instants.end());
  const auto& pads = l.tactile_cells[grasp - l.tactile_instants.begin()];
  EXPECT_EQ(pads.size(), 6u);
  int lit = 0;
  for (const PixelRect& r : pads) {
    ASSERT_FALSE(r.empty());
    EXPECT_GE(r.x, l.tactile.x);
    EXPECT_LE(r.right(), l.tactile.right());
    EXPECT_LE(r.bottom(), l.tactile.bottom());
    lit += !uniform(report.image, r);
  }
  EXPECT_GE(lit, 3) << "engine " << trial().engine << ": fewer than three pads show contact";
  EXPECT_FALSE(uniform(report.image, l.colour_bar));
  // The 3D snapshots were rendered (the scene file is in the recording's meta).
  for (const auto& n : report.notes) EXPECT_EQ(n.find("scene:"), std::string::npos) << n;
  for (const PixelRect& r : l.snapshots) EXPECT_FALSE(uniform(report.image, r));
}

TEST(TrialReport, WriteTrialReportWritesReportPngInTheTrialDirectory) {
  ReportOptions options;
  options.snapshots = false;
  const std::string path = writeTrialReport(trial().dir.string(), options);
  EXPECT_EQ(path, (trial().dir / "report.png").string());
  const ImageRGB8 back = readPng(path);
  EXPECT_EQ(back.width, kTrialReportWidth);
  EXPECT_EQ(back.height, kTrialReportHeight);
}

TEST(TrialReport, MissingFilesGiveNotAvailablePanelsNotErrors) {
  const fs::path dir = trial().dir / "only_recording";
  fs::create_directories(dir);
  fs::copy_file(trial().dir / "recording.gsrec", dir / "recording.gsrec", fs::copy_options::overwrite_existing);
  ReportOptions options;
  options.snapshots = false;
  const TrialReport report = buildTrialReport(dir.string(), options);
  EXPECT_EQ(report.image.width, kTrialReportWidth);
  std::set<std::string> notes(report.notes.begin(), report.notes.end());
  EXPECT_TRUE(notes.count("no result.json"));
  EXPECT_TRUE(notes.count("no plan.json"));
  EXPECT_TRUE(notes.count("no camera.png"));
  // The recording alone still fills the tactile panel.
  EXPECT_FALSE(report.layout.tactile_cells.empty());
}

TEST(TrialReport, PlanAndCameraFillTheirPanels) {
  const fs::path dir = trial().dir / "with_plan";
  fs::create_directories(dir);
  // A camera picture of a disc and the plan that goes with it: a circle contour, three fingers.
  ImageRGB8 camera(640, 480, Rgb8{140, 140, 140});
  json outline = json::array(), contour = json::array(), fingers = json::array();
  for (int v = 0; v < 480; ++v)
    for (int u = 0; u < 640; ++u)
      if (std::hypot(u - 320, v - 240) < 60) camera.at(u, v) = {230, 90, 20};
  for (int k = 0; k < 64; ++k) {
    const double a = 2 * kPi * k / 64;
    outline.push_back({320 + 60 * std::cos(a), 240 + 60 * std::sin(a)});
    contour.push_back({0.033 * std::cos(a), 0.033 * std::sin(a)});
  }
  for (int i = 0; i < 3; ++i) {
    const double a = 2 * kPi * i / 3;
    const double c = std::cos(a), s = std::sin(a);
    fingers.push_back({{"open_point", {0.09 * c, 0.09 * s}}, {"direction", {-c, -s}}, {"touch_point", {0.033 * c, 0.033 * s}},
                       {"normal", {c, s}}});
  }
  writePng((dir / "camera.png").string(), camera);
  json rejected = {{"x", 0.01}, {"y", 0.0}, {"status", "collision"}, {"detail", "palm hits the object"}, {"f2d", 0.4},
                   {"fingers", fingers}};
  for (auto& f : rejected["fingers"]) f["touch_point"][0] = f["touch_point"][0].get<double>() + 0.01;
  writeJson(dir / "plan.json", {{"blob", {{"outline_px", outline}, {"area_px", 11300}}},
                                {"bounding_volume", {{"contour", contour}, {"zmax", 0.12}}},
                                {"chosen", {{"x", 0}, {"y", 0}, {"theta", 0}, {"phi", kPi / 3}, {"f2d", 0.01}, {"fingers", fingers}}},
                                {"best_rejected", json::array({rejected})}});
  writeJson(dir / "result.json",
            {{"trial", "disc-3"}, {"object", "can"}, {"support", 1}, {"case", 2}, {"engine", "bullet"}, {"seed", 3},
             {"outcome", "object_slipped"},
             {"metrics", {{"f2d", 0.01}, {"force_closure", true}, {"epsilon", 0.082}, {"f", 0.41}, {"t", 0.12}, {"slip", 0.024}}}});
  ReportOptions options;
  options.snapshots = false;
  const TrialReport report = buildTrialReport(dir.string(), options);
  keep(report.image, "trial_report_plan_panels.png");
  EXPECT_TRUE(report.notes.size() == 1 && report.notes[0] == "no recording.gsrec");
  EXPECT_FALSE(uniform(report.image, report.layout.camera));
  EXPECT_FALSE(uniform(report.image, report.layout.top_view));
}

TEST(TrialReport, BadDirectoriesAndStrictBadFilesAreInputErrorsNamingThem) {
  EXPECT_THROW(buildTrialReport((trial().dir / "nope").string()), InputError);
  const fs::path empty = trial().dir / "empty";
  fs::create_directories(empty);
  EXPECT_THROW(buildTrialReport(empty.string()), InputError);
  const fs::path bad = trial().dir / "bad";
  fs::create_directories(bad);
  std::ofstream(bad / "result.json") << "{ not json";
  ReportOptions strict;
  strict.strict = true;
  strict.snapshots = false;
  try {
    buildTrialReport(bad.string(), strict);
    ADD_FAILURE() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("result.json"), std::string::npos) << e.what();
  }
  ReportOptions lenient = strict;
  lenient.strict = false;
  const TrialReport report = buildTrialReport(bad.string(), lenient);
  ASSERT_FALSE(report.notes.empty());
  EXPECT_NE(report.notes[0].find("result.json: "), std::string::npos) << report.notes[0];
}

TEST(CampaignSummary, CellsAreColouredBySuccess) {
  const std::vector<json> results = {
      {{"object", "can"}, {"support", 0}, {"case", 0}, {"engine", "bullet"}, {"outcome", "success"},
       {"metrics", {{"epsilon", 0.08}, {"f", 0.4}, {"t", 0.1}}}},
      {{"object", "can"}, {"support", 1}, {"case", 0}, {"engine", "bullet"}, {"outcome", "object_dropped"},
       {"metrics", {{"epsilon", -0.01}, {"f", 0.0}, {"t", 0.0}}}},
      {{"object", "banana"}, {"support", 0}, {"case", 0}, {"engine", "bullet"}, {"outcome", "object_slipped"}}};
  const CampaignSummary summary = buildCampaignSummary(results, "test campaign");
  keep(summary.image, "campaign_summary.png");
  EXPECT_GE(summary.image.width, 900);
  EXPECT_GE(summary.image.height, 400);
  const SummaryCell* ok = nullptr;
  const SummaryCell* dropped = nullptr;
  for (const auto& c : summary.cells) {
    EXPECT_LE(c.rect.right(), summary.image.width);
    EXPECT_LE(c.rect.bottom(), summary.image.height);
    if (c.object == "can" && c.support == "0" && c.case_id == "0") ok = &c;
    if (c.object == "can" && c.support == "1" && c.case_id == "0") dropped = &c;
  }
  ASSERT_TRUE(ok && dropped);
  EXPECT_EQ(ok->successes, 1);
  EXPECT_EQ(dropped->successes, 0);
  // Background (a corner inside the border) differs between a success and a failure cell.
  const Rgb8 a = summary.image.at(ok->rect.x + 4, ok->rect.y + 4), b = summary.image.at(dropped->rect.x + 4, dropped->rect.y + 4);
  EXPECT_NE(a, b);
  EXPECT_GT(a.g, a.r);
  EXPECT_GT(b.r, b.g);
  EXPECT_FALSE(uniform(summary.image, ok->rect));  // the numbers are drawn on it
}

TEST(CampaignSummary, ParallelSummariesAreSerialisedAndIdentical) {
  // ImGui has one global context: reports from campaign worker threads must queue, not collide.
  const std::vector<json> results = {{{"object", "can"}, {"support", 0}, {"case", 1}, {"outcome", "success"}},
                                     {{"object", "ball"}, {"support", 0}, {"case", 1}, {"outcome", "timeout"}}};
  ImageRGB8 a, b;
  std::thread t1([&] { a = composeCampaignSummary(results); });
  std::thread t2([&] { b = composeCampaignSummary(results); });
  t1.join();
  t2.join();
  ASSERT_FALSE(a.empty());
  EXPECT_TRUE(a.data == b.data) << "the same results must give the same pixels";
}

TEST(CampaignSummary, ReadsResultsJsonlAndSkipsATruncatedLastLine) {
  const fs::path path = trial().dir / "results.jsonl";
  std::ofstream(path) << "{\"object\": \"can\", \"outcome\": \"success\"}\n\n{\"object\": \"ball\"}\n{\"object\": ";
  EXPECT_EQ(readResultsJsonl(path.string()).size(), 2u);
  std::ofstream(path) << "{\"object\": \"can\"}\nnot json\n";
  try {
    readResultsJsonl(path.string());
    ADD_FAILURE() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("results.jsonl:2"), std::string::npos) << e.what();
  }
}

TEST(ReportColours, MagnitudeMapGetsLighterAndRateMapGoesRedToGreen) {
  double last = -1;
  for (int k = 0; k <= 20; ++k) {
    const Rgb8 c = magnitudeColour(k / 20.0);
    const double luma = 0.299 * c.r + 0.587 * c.g + 0.114 * c.b;
    EXPECT_GT(luma, last) << "at " << k / 20.0;
    last = luma;
  }
  EXPECT_EQ(magnitudeColour(-1), magnitudeColour(0));
  EXPECT_EQ(magnitudeColour(7), magnitudeColour(1));
  EXPECT_GT(rateColour(0).r, rateColour(0).g);
  EXPECT_GT(rateColour(1).g, rateColour(1).r);
}

TEST(ReportAxes, TicksAreRoundNumbers) {
  EXPECT_DOUBLE_EQ(niceStep(0, 1, 5), 0.2);
  EXPECT_DOUBLE_EQ(niceStep(0, 73, 5), 20);
  const auto t = niceTicks(-0.3, 1.05, 5);  // step 0.5 (0.27 rounded up)
  ASSERT_EQ(t.size(), 3u);
  EXPECT_NEAR(t.front(), 0.0, 1e-12);
  EXPECT_NEAR(t.back(), 1.0, 1e-12);
  EXPECT_DOUBLE_EQ(niceCeil(37, 5), 40);
  EXPECT_EQ(tickLabel(0.25, 0.25), "0.25");
  EXPECT_EQ(tickLabel(-1e-17, 0.5), "0.0");
  EXPECT_EQ(tickLabel(40, 20), "40");
}

}  // namespace
}  // namespace graspsim::render::report
