// Trial reports and campaign summaries (grasp/report/): composed off-screen from a trial
// directory and from typed results. The trial is the SDH closing on a cylinder, simulated by a
// real engine when one is built in (a synthetic recording with tactile blobs otherwise). Needs a
// GL context.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <optional>
#include <set>
#include <thread>

#include <nlohmann/json.hpp>

#include "core/common/error.h"
#include "core/physics/physics_engine.h"
#include "core/sim/recording.h"
#include "grasp/report/campaign_summary.h"
#include "grasp/report/trial_data.h"
#include "grasp/report/trial_report.h"
#include "grasp/results/result_json.h"
#include "grasp/results/results_file.h"
#include "render/png_io.h"
#include "tests/core/sim/sim_fixtures.h"

namespace graspsim::report {
namespace {

namespace fs = std::filesystem;
using json = nlohmann::json;
using render::ImageRGB8;
using render::Rgb8;

// Parked in a corner of the table while the hand opens, then moved under it.
const char* kCan =
    "<body name='can' kind='rigid' material='aluminum' density='800' pos='0.2 0.2 0.06'>"
    "<geom type='cylinder' radius='0.033' length='0.12' color='0.85 0.3 0.1'/></body>";

void writeJson(const fs::path& path, const json& j) { std::ofstream(path) << j.dump(2) << "\n"; }

TrialResult result(const std::string& trial, const std::string& object, int support, int case_id, Outcome outcome) {
  TrialResult r;
  r.trial = trial;
  r.object = object;
  r.support = support;
  r.case_id = case_id;
  r.outcome = outcome;
  r.engine = "bullet";
  return r;
}

QualityRecord quality(double epsilon, double f, double t) {
  QualityRecord q;
  q.force_closure = epsilon > 0;
  q.epsilon = epsilon, q.f = f, q.t = t;
  q.contacts = 4;
  return q;
}

// Pads that touch the object close on it over 0.2 s after first touch: a blob per pad.
// `kept`: the recording as the writer keeps it in memory for a report (RecordingWriter::keepCopy).
void writeSyntheticRecording(const fs::path& path, SceneModelPtr model, const json& meta, std::optional<Recording>& kept) {
  TactileSystem tactile(*model);
  RecordingWriter rec(path.string(), *model, &tactile, 0.005, "synthetic", meta);
  rec.keepCopy();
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
  kept = rec.takeCopy();
}

// The SDH opens to the planner's pre-shape, the can is put under it, and the fingers close on it
// (proximal -0.7 -> 0.5 rad, distal 0.7 -> 1.3 rad, as the planner's closing does); recorded from
// the moment the can is in place.
void simulateGrasp(SceneModelPtr model, const std::string& engine, const fs::path& path, const json& meta,
                   std::optional<Recording>& kept) {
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
  rec.keepCopy();
  long k = 0;
  run.run(1.5, [&] {
    if (run.sim.time() > 0.55) set(0.5, 1.3);
    if (k++ % 5 == 0) rec.write(run.sim, &run.tactile);
  });
  kept = rec.takeCopy();
}

// The trial directory every report test reads: scene.xml, recording.gsrec, result.json.
struct CylinderTrial {
  fs::path dir;
  std::string engine;
  std::optional<Recording> kept;  // recording.gsrec as its writer kept it in memory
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
      writeSyntheticRecording(dir / "recording.gsrec", model, meta, kept);
    } else {
      simulateGrasp(model, engine, dir / "recording.gsrec", meta, kept);
    }
    TrialResult r = result("cylinder-0", "can", 0, 1, Outcome::Success);
    r.engine = engine;
    r.seed = 7;  // no instants: the report estimates them from the recording
    writeJson(dir / "result.json", resultToJson(r));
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

// Saved for people to look at (tests/grasp/CMakeLists.txt: GRASPSIM_ARTIFACT_DIR).
void keep(const ImageRGB8& image, const std::string& name) {
  render::writePng(std::string(GRASPSIM_ARTIFACT_DIR) + "/" + name, image);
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

// A trial hands its report the recording it has just written instead of letting it read the file
// back (grasp/trial/trial.cc): the picture must be the one the files give, pixel for pixel.
TEST(TrialReport, FromTheRecordingInMemoryEqualsTheReportFromTheFiles) {
  ASSERT_TRUE(trial().kept);
  const TrialReport from_file = buildTrialReport(trial().dir.string());
  const TrialReport from_memory = buildTrialReport(trial().dir.string(), *trial().kept);
  ASSERT_EQ(from_memory.image.width, from_file.image.width);
  ASSERT_EQ(from_memory.image.height, from_file.image.height);
  EXPECT_TRUE(from_memory.image.data == from_file.image.data) << "the reports differ";
  EXPECT_EQ(from_memory.notes, from_file.notes);
  for (const PixelRect& r : from_file.layout.snapshots) EXPECT_FALSE(uniform(from_file.image, r)) << "no 3D snapshot drawn";
  // A kept recording without frames is refused as the file's would be.
  Recording empty = *trial().kept;
  empty.frames.clear();
  const TrialReport no_frames = buildTrialReport(trial().dir.string(), empty);
  EXPECT_TRUE(std::any_of(no_frames.notes.begin(), no_frames.notes.end(),
                          [](const std::string& n) { return n.find("holds no frames") != std::string::npos; }));
}

// The GUI's GL context and fonts are kept from picture to picture of one size, and the snapshots'
// 3D renderer per thread (a campaign worker draws report after report): a report drawn on the
// kept ones must equal one drawn on fresh ones (`before`: the first report of this process).
TEST(TrialReport, AReportOnTheKeptGuiEqualsOneOnAFreshGui) {
  const TrialReport before = buildTrialReport(trial().dir.string());
  // A picture of another size replaces the kept GUI, so the next report gets a fresh one.
  const ImageRGB8 summary = composeCampaignSummary({result("can-0", "can", 0, 1, Outcome::Success)});
  ASSERT_FALSE(summary.width == before.image.width && summary.height == before.image.height);
  const TrialReport fresh = buildTrialReport(trial().dir.string());
  const TrialReport kept = buildTrialReport(trial().dir.string());
  EXPECT_TRUE(fresh.image.data == before.image.data) << "a fresh GUI drew another report";
  EXPECT_TRUE(kept.image.data == fresh.image.data) << "the kept GUI drew another report";
}

TEST(TrialReport, WriteTrialReportWritesReportPngInTheTrialDirectory) {
  ReportOptions options;
  options.snapshots = false;
  const std::string path = writeTrialReport(trial().dir.string(), options);
  EXPECT_EQ(path, (trial().dir / "report.png").string());
  const ImageRGB8 back = render::readPng(path);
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
  render::writePng((dir / "camera.png").string(), camera);
  json rejected = {{"x", 0.01}, {"y", 0.0}, {"status", "collision"}, {"detail", "palm hits the object"}, {"f2d", 0.4},
                   {"fingers", fingers}};
  for (auto& f : rejected["fingers"]) f["touch_point"][0] = f["touch_point"][0].get<double>() + 0.01;
  writeJson(dir / "plan.json", {{"blob", {{"outline_px", outline}, {"area_px", 11300}}},
                                {"bounding_volume", {{"contour", contour}, {"zmax", 0.12}}},
                                {"chosen", {{"x", 0}, {"y", 0}, {"theta", 0}, {"phi", kPi / 3}, {"f2d", 0.01}, {"fingers", fingers}}},
                                {"best_rejected", json::array({rejected})}});
  TrialResult r = result("disc-3", "can", 1, 2, Outcome::ObjectSlipped);
  r.seed = 3;
  r.f2d = 0.01;
  r.slip = 0.024;
  r.quality_before_lift = quality(0.09, 0.45, 0.13);
  r.quality = quality(0.082, 0.41, 0.12);
  writeJson(dir / "result.json", resultToJson(r));
  ReportOptions options;
  options.snapshots = false;
  const TrialReport report = buildTrialReport(dir.string(), options);
  keep(report.image, "trial_report_plan_panels.png");
  EXPECT_TRUE(report.notes.size() == 1 && report.notes[0] == "no recording.gsrec");
  EXPECT_FALSE(uniform(report.image, report.layout.camera));
  EXPECT_FALSE(uniform(report.image, report.layout.top_view));
}

// A trial directory whose result.json cannot be read: with strict, an InputError whose message
// holds each of `words`; without, the report is drawn and its first note quotes the reason.
void expectStrictErrorOrNote(const fs::path& dir, const std::vector<std::string>& words) {
  ReportOptions strict;
  strict.strict = true;
  strict.snapshots = false;
  try {
    buildTrialReport(dir.string(), strict);
    ADD_FAILURE() << "no error";
  } catch (const InputError& e) {
    for (const auto& w : words) EXPECT_NE(std::string(e.what()).find(w), std::string::npos) << e.what();
  }
  ReportOptions lenient = strict;
  lenient.strict = false;
  const TrialReport report = buildTrialReport(dir.string(), lenient);
  EXPECT_EQ(report.image.width, kTrialReportWidth);
  ASSERT_FALSE(report.notes.empty());
  EXPECT_EQ(report.notes[0].rfind("result.json: ", 0), 0u) << report.notes[0];
}

TEST(TrialReport, BadDirectoriesAndStrictBadFilesAreInputErrorsNamingThem) {
  EXPECT_THROW(buildTrialReport((trial().dir / "nope").string()), InputError);
  const fs::path empty = trial().dir / "empty";
  fs::create_directories(empty);
  EXPECT_THROW(buildTrialReport(empty.string()), InputError);
  const fs::path bad = trial().dir / "bad";
  fs::create_directories(bad);
  std::ofstream(bad / "result.json") << "{ not json";
  expectStrictErrorOrNote(bad, {"result.json", "malformed JSON"});
}

TEST(TrialReport, AResultThatIsNotATrialResultIsANoteOrAStrictError) {
  // Well-formed JSON, but not a result: the typed reader refuses an unknown outcome.
  const fs::path dir = trial().dir / "unknown_outcome";
  fs::create_directories(dir);
  writeJson(dir / "result.json", {{"trial", "x-1"}, {"object", "can"}, {"outcome", "flew_away"}});
  expectStrictErrorOrNote(dir, {"result.json", "outcome", "flew_away"});
}

TEST(TrialData, InstantsComeFromTheResultElseFromTheRecording) {
  const fs::path dir = trial().dir / "instants";
  fs::create_directories(dir);
  fs::copy_file(trial().dir / "recording.gsrec", dir / "recording.gsrec", fs::copy_options::overwrite_existing);
  const Recording rec = readRecording((dir / "recording.gsrec").string());
  ASSERT_GT(rec.frames.size(), 30u);
  TrialResult r = result("instants-0", "can", 0, 1, Outcome::ObjectDropped);
  r.instants.first_touch = rec.frames[10].time;                                  // exactly a frame
  r.instants.grasp = 0.5 * (rec.frames[20].time + rec.frames[21].time);          // between two frames
  r.instants.after_lift = -1;                                                    // never reached
  writeJson(dir / "result.json", resultToJson(r));

  const TrialData data = loadTrialData(dir.string(), true);
  ASSERT_TRUE(data.result);
  EXPECT_EQ(data.result->outcome, Outcome::ObjectDropped);
  const std::vector<ReportInstant> instants = reportInstants(data);
  ASSERT_EQ(instants.size(), 3u);
  EXPECT_EQ(instants[0].key, "first_touch");
  EXPECT_FALSE(instants[0].estimated);
  EXPECT_EQ(instants[0].time, r.instants.first_touch);
  EXPECT_EQ(instants[0].frame, 10);
  EXPECT_EQ(instants[1].key, "grasp");
  EXPECT_FALSE(instants[1].estimated);
  EXPECT_EQ(instants[1].frame, 21) << "the first frame at or after the instant";
  // No lift in the result: the end of the recording stands in, and says so.
  EXPECT_EQ(instants[2].key, "after_lift");
  EXPECT_TRUE(instants[2].estimated);
  EXPECT_EQ(instants[2].label, "end of recording");
  EXPECT_EQ(instants[2].frame, int(rec.frames.size()) - 1);
  EXPECT_EQ(instants[2].time, rec.frames.back().time);
}

// Three objects over two support modes: a success and a drop of the can in one cell.
std::vector<TrialResult> summaryResults() {
  std::vector<TrialResult> rs = {result("can-0", "can", 0, 1, Outcome::Success),
                                 result("can-1", "can", 0, 1, Outcome::ObjectDropped),
                                 result("can-2", "can", 1, 1, Outcome::ObjectDropped),
                                 result("banana-0", "banana", 0, 1, Outcome::ObjectSlipped),
                                 result("ball-0", "ball", 1, 1, Outcome::Success)};
  rs[0].quality = quality(0.08, 0.4, 0.1);
  rs[1].quality = quality(-0.01, 0.0, 0.0);  // a failure's quality counts in no mean
  rs[2].quality = quality(-0.02, 0.0, 0.0);
  rs[4].quality = quality(0.05, 0.2, 0.05);
  return rs;
}

const SummaryCell* findCell(const CampaignSummary& s, const std::string& object, std::optional<int> support,
                            std::optional<int> case_id) {
  for (const auto& c : s.cells)
    if (c.object == object && c.support == support && c.case_id == case_id) return &c;
  return nullptr;
}

TEST(CampaignSummary, CellsAreColouredBySuccess) {
  const CampaignSummary summary = buildCampaignSummary(summaryResults(), "test campaign");
  keep(summary.image, "campaign_summary.png");
  EXPECT_GE(summary.image.width, 900);
  EXPECT_GE(summary.image.height, 400);
  for (const auto& c : summary.cells) {
    EXPECT_LE(c.rect.right(), summary.image.width);
    EXPECT_LE(c.rect.bottom(), summary.image.height);
  }
  const SummaryCell* half = findCell(summary, "can", 0, 1);
  const SummaryCell* dropped = findCell(summary, "can", 1, 1);
  const SummaryCell* ok = findCell(summary, "ball", 1, 1);
  ASSERT_TRUE(half && dropped && ok);
  EXPECT_EQ(half->stats.successes, 1);
  EXPECT_EQ(half->stats.trials, 2);
  EXPECT_EQ(dropped->stats.successes, 0);
  // Background (a corner inside the border) differs between a success and a failure cell.
  const Rgb8 a = summary.image.at(ok->rect.x + 4, ok->rect.y + 4), b = summary.image.at(dropped->rect.x + 4, dropped->rect.y + 4);
  EXPECT_NE(a, b);
  EXPECT_GT(a.g, a.r);
  EXPECT_GT(b.r, b.g);
  EXPECT_FALSE(uniform(summary.image, ok->rect));  // the numbers are drawn on it
}

TEST(CampaignSummary, CellNumbersAreTheResultStatisticsOfTheirTrials) {
  const std::vector<TrialResult> rs = summaryResults();
  const CampaignSummary summary = buildCampaignSummary(rs);
  // Mean epsilon over the successful grasps only: the dropped can's -0.01 does not count.
  const SummaryCell* half = findCell(summary, "can", 0, 1);
  ASSERT_TRUE(half);
  EXPECT_DOUBLE_EQ(half->stats.mean_epsilon, 0.08);
  EXPECT_DOUBLE_EQ(half->stats.qf, 2.5);  // sqrt(mean f^-2) of the one success, f = 0.4
  // Totals: per object, per (support, case), and all, each as summarizeResults has them.
  const SummaryCell* can = findCell(summary, "can", std::nullopt, std::nullopt);
  const SummaryCell* support1 = findCell(summary, "", 1, 1);
  const SummaryCell* all = findCell(summary, "", std::nullopt, std::nullopt);
  ASSERT_TRUE(can && support1 && all);
  EXPECT_EQ(can->stats.trials, 3);
  EXPECT_EQ(can->stats.successes, 1);
  EXPECT_EQ(support1->stats.trials, 2);
  EXPECT_DOUBLE_EQ(support1->stats.mean_epsilon, 0.05);
  const ResultStatistics expected = summarizeResults(rs);
  EXPECT_EQ(all->stats.trials, expected.trials);
  EXPECT_EQ(all->stats.successes, expected.successes);
  EXPECT_EQ(all->stats.mean_epsilon, expected.mean_epsilon);
  EXPECT_EQ(all->stats.qf, expected.qf);
  EXPECT_EQ(all->stats.qt, expected.qt);
  EXPECT_EQ(all->stats.outcomes, expected.outcomes);
  EXPECT_NEAR(all->stats.mean_epsilon, 0.065, 1e-15);
  // One row per object, in name order, and one cell per (row, column) plus the totals.
  EXPECT_EQ(summary.cells.size(), (3u + 1) * (2 + 1));
}

TEST(CampaignSummary, ResultsInAnyOrderGiveTheSamePixels) {
  // Campaign workers finish in any order; the summary must not depend on it.
  std::vector<TrialResult> rs = summaryResults();
  const ImageRGB8 a = composeCampaignSummary(rs, "order");
  std::reverse(rs.begin(), rs.end());
  const ImageRGB8 b = composeCampaignSummary(rs, "order");
  ASSERT_FALSE(a.empty());
  EXPECT_TRUE(a.data == b.data);
}

TEST(CampaignSummary, ParallelSummariesAreSerialisedAndIdentical) {
  // ImGui has one global context: reports from campaign worker threads must queue, not collide.
  const std::vector<TrialResult> results = {result("can-0", "can", 0, 1, Outcome::Success),
                                            result("ball-0", "ball", 0, 1, Outcome::Timeout)};
  ImageRGB8 a, b;
  std::thread t1([&] { a = composeCampaignSummary(results); });
  std::thread t2([&] { b = composeCampaignSummary(results); });
  t1.join();
  t2.join();
  ASSERT_FALSE(a.empty());
  EXPECT_TRUE(a.data == b.data) << "the same results must give the same pixels";
}

TEST(CampaignSummary, EmptyCampaignSaysNoResultsYet) {
  const CampaignSummary summary = buildCampaignSummary({}, "nothing yet");
  EXPECT_GE(summary.image.width, 900);
  ASSERT_EQ(summary.cells.size(), 1u);  // the grand total alone
  EXPECT_EQ(summary.cells[0].stats.trials, 0);
  EXPECT_TRUE(std::isnan(summary.cells[0].stats.mean_epsilon));
}

TEST(CampaignSummaryInput, ResultsFileSkipsATornLastLineAndNamesABadLine) {
  // What `graspsim report --summary` reads: typed results from results.jsonl.
  const fs::path path = trial().dir / "results.jsonl";
  const std::string can = resultToJson(result("can-0", "can", 0, 1, Outcome::Success)).dump();
  const std::string ball = resultToJson(result("ball-0", "ball", 0, 1, Outcome::Timeout)).dump();
  std::ofstream(path) << can << "\n\n" << ball << "\n{\"trial\": ";
  const ResultsFile file = readResultsFile(path.string());
  ASSERT_EQ(file.results.size(), 2u);
  EXPECT_EQ(file.results[1].outcome, Outcome::Timeout);
  EXPECT_FALSE(file.torn_last_line.empty());
  std::ofstream(path) << can << "\nnot json\n";
  try {
    readResultsFile(path.string());
    ADD_FAILURE() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("results.jsonl:2"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace graspsim::report
