// Copyright 2026 trench_finder developers. Apache-2.0.
#include "trench_finder/mission/figures.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <cstdlib>
#include <limits>
#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>
#include <string>
#include <vector>

#include "support/scratch_dir.h"

namespace trench_finder::mission {
namespace {

constexpr float kNaNf = std::numeric_limits<float>::quiet_NaN();

const std::string kScratchRoot = test::scratchRoot("tf_fig_");
[[maybe_unused]] ::testing::Environment* const kScratchCleanup =
    ::testing::AddGlobalTestEnvironment(new test::ScratchCleanup(kScratchRoot));
std::string scratchDir() { return test::scratchDirIn(kScratchRoot); }

// The pixel of image `img` containing world point `w`.
cv::Vec3b pixelAt(const cv::Mat& img, const FigureLayout& l, const core::Point2& w) {
  const core::Point2 p = l.toPixel(w);
  return img.at<cv::Vec3b>(static_cast<int>(std::floor(p.y())),
                           static_cast<int>(std::floor(p.x())));
}

bool isRed(const cv::Vec3b& c) { return c[2] > 200 && c[1] < 80 && c[0] < 80; }
bool isBlue(const cv::Vec3b& c) { return c[0] > 180 && c[2] < 60; }
bool isGreen(const cv::Vec3b& c) { return c[1] > 150 && c[0] < 80 && c[2] < 80; }
bool isMagenta(const cv::Vec3b& c) { return c[0] > 200 && c[2] > 200 && c[1] < 80; }
bool isCyan(const cv::Vec3b& c) { return c[0] > 200 && c[1] > 170 && c[2] < 60; }
bool isBlack(const cv::Vec3b& c) { return c[0] < 60 && c[1] < 60 && c[2] < 60; }
bool isWhite(const cv::Vec3b& c) { return c[0] > 230 && c[1] > 230 && c[2] > 230; }
int luminance(const cv::Vec3b& c) { return (c[0] + 2 * c[1] + c[2]) / 4; }

// True when some pixel within `radius` px of world point `w` satisfies `pred`.
template <typename Pred>
bool anyNear(const cv::Mat& img, const FigureLayout& l, const core::Point2& w, int radius,
             Pred pred) {
  const core::Point2 p = l.toPixel(w);
  const int cx = static_cast<int>(std::floor(p.x()));
  const int cy = static_cast<int>(std::floor(p.y()));
  for (int dy = -radius; dy <= radius; ++dy) {
    for (int dx = -radius; dx <= radius; ++dx) {
      const int x = cx + dx;
      const int y = cy + dy;
      if (x < 0 || y < 0 || x >= img.cols || y >= img.rows) continue;
      if (pred(img.at<cv::Vec3b>(y, x))) return true;
    }
  }
  return false;
}

// 1000 m x 1000 m at 10 m (100 x 100 cells), lower-left (0, 0). Row 0 = NORTH: the north
// half is deep (10 m), the south half shallow (2 m); a 100 m x 100 m land patch (no data)
// in the south-west corner.
sim::Bathymetry northDeepBathymetry() {
  constexpr int kN = 100;
  std::vector<float> d(static_cast<std::size_t>(kN * kN));
  for (int r = 0; r < kN; ++r) {
    for (int c = 0; c < kN; ++c) {
      float v = r < kN / 2 ? 10.0f : 2.0f;
      if (r >= kN - 10 && c < 10) v = kNaNf;
      d[static_cast<std::size_t>(r * kN + c)] = v;
    }
  }
  return sim::Bathymetry(kN, kN, 10.0, 0.0, 0.0, d, "north_deep");
}

// A straight run north along x = 500 from y = 150 to y = 850; the estimate 200 m east.
// `corrected_x_m` east of the estimate: the drift correction the behavior used (none: 0).
MissionRecord northboundRecord(double corrected_x_m = 0.0) {
  MissionRecord r;
  for (int i = 0; i <= 700; ++i) {
    TrackSample s;
    s.t_s = i;
    s.truth.position_m = {500.0, 150.0 + i};
    s.truth.heading_rad = core::kPi / 2.0;
    s.estimate.position_m = {700.0, 150.0 + i};
    s.corrected_m = s.estimate.position_m + core::Point2(corrected_x_m, 0.0);
    r.track.push_back(s);
    r.path.push_back({s.t_s, s.truth.position_m, s.estimate.position_m, s.corrected_m});
  }
  return r;
}

const core::Box2 kZone{100.0, 100.0, 900.0, 900.0};
const core::Box2 kWorld{0.0, 0.0, 1000.0, 1000.0};
// A "contour" along y = 300 (any polyline will do for drawing), and a short piece across the
// true track at y = 600.
const std::vector<sim::Polyline> kContour = {{{200.0, 300.0}, {450.0, 300.0}},
                                             {{480.0, 600.0}, {520.0, 600.0}}};

// ---------------------------------------------------------------------------
// Layout.
// ---------------------------------------------------------------------------

TEST(FigureLayout, GivenCharlesBasinViewWhenLaidOutThenThousandPixelPlotAndNorthUp) {
  FigureLayout l;
  ASSERT_TRUE(figureLayout(core::Box2{0.0, 0.0, 2200.0, 1800.0}, 1000, &l));
  EXPECT_EQ(l.plot_width_px, 1000);
  EXPECT_EQ(l.plot_height_px, 818);
  EXPECT_GE(l.image_width_px, 1000);
  EXPECT_LE(l.image_width_px, 1400);
  EXPECT_EQ(l.image_width_px, l.plot_left_px + 1000 + 260);
  EXPECT_NEAR(l.px_per_m, 1000.0 / 2200.0, 1e-12);
  // North-west corner at the plot's top-left, south-east at its bottom-right.
  EXPECT_NEAR(l.toPixel({0.0, 1800.0}).x(), l.plot_left_px, 1e-9);
  EXPECT_NEAR(l.toPixel({0.0, 1800.0}).y(), l.plot_top_px, 1e-9);
  EXPECT_NEAR(l.toPixel({2200.0, 0.0}).y(), l.plot_top_px + 1800.0 * l.px_per_m, 1e-9);
  EXPECT_LT(l.toPixel({100.0, 1000.0}).y(), l.toPixel({100.0, 500.0}).y()) << "north is up";
}

TEST(FigureLayout, GivenTallViewWhenLaidOutThenHeightCappedAndWidthNarrowed) {
  FigureLayout l;
  ASSERT_TRUE(figureLayout(core::Box2{0.0, 0.0, 100.0, 1000.0}, 1000, &l));
  EXPECT_EQ(l.plot_height_px, 1200);
  EXPECT_EQ(l.plot_width_px, 120);
  EXPECT_NEAR(l.px_per_m, 1.2, 1e-12);
}

TEST(FigureLayout, GivenInvalidViewWhenLaidOutThenFalse) {
  FigureLayout l;
  EXPECT_FALSE(figureLayout(core::Box2{}, 1000, &l));
  EXPECT_FALSE(figureLayout(core::Box2{10.0, 0.0, 0.0, 10.0}, 1000, &l));
  EXPECT_FALSE(figureLayout(core::Box2{0.0, 0.0, std::nan(""), 10.0}, 1000, &l));
  EXPECT_FALSE(figureLayout(kWorld, 1000, nullptr));
}

// ---------------------------------------------------------------------------
// Track figure.
// ---------------------------------------------------------------------------

class TrackFigure : public ::testing::Test {
 protected:
  void SetUp() override {
    path_ = scratchDir() + "/track.png";
    options_.title = "Mission test: vehicle path";
    options_.view = kWorld;
    options_.target_level_m = 7.0;
    ASSERT_TRUE(figureLayout(kWorld, options_.plot_width_px, &layout_));
  }
  cv::Mat drawAndRead(double corrected_x_m = 0.0) {
    std::string error;
    EXPECT_TRUE(drawTrackFigure(path_, northDeepBathymetry(), kZone, kContour,
                                northboundRecord(corrected_x_m), options_, &error))
        << error;
    return cv::imread(path_, cv::IMREAD_COLOR);
  }
  std::string path_;
  TrackFigureOptions options_;
  FigureLayout layout_;
};

TEST_F(TrackFigure, GivenMissionWhenDrawnThenPngOfLayoutSize) {
  const cv::Mat img = drawAndRead();
  ASSERT_FALSE(img.empty());
  EXPECT_EQ(img.cols, layout_.image_width_px);
  EXPECT_EQ(img.rows, layout_.image_height_px);
  EXPECT_GE(img.cols, 1000);
  EXPECT_LE(img.cols, 1400);
}

TEST_F(TrackFigure, GivenContourWhenDrawnThenRedPixelsOnItAndNotAway) {
  const cv::Mat img = drawAndRead();
  ASSERT_FALSE(img.empty());
  EXPECT_TRUE(isRed(pixelAt(img, layout_, {300.0, 300.0})));
  EXPECT_TRUE(isRed(pixelAt(img, layout_, {400.0, 300.0})));
  EXPECT_FALSE(anyNear(img, layout_, {300.0, 350.0}, 3, isRed)) << "50 m off the contour";
  EXPECT_FALSE(anyNear(img, layout_, {300.0, 700.0}, 3, isRed)) << "the mirror image (south up)";
  EXPECT_TRUE(isRed(pixelAt(img, layout_, {500.0, 600.0})))
      << "the contour is drawn over the track";
}

TEST_F(TrackFigure, GivenNorthboundTrackWhenDrawnThenStartLowEndHighTrackBlack) {
  const cv::Mat img = drawAndRead();
  ASSERT_FALSE(img.empty());
  const core::Point2 start_px = layout_.toPixel({500.0, 150.0});
  const core::Point2 end_px = layout_.toPixel({500.0, 850.0});
  ASSERT_GT(start_px.y(), end_px.y()) << "the south start is lower in the image";
  EXPECT_TRUE(isGreen(pixelAt(img, layout_, {500.0, 150.0}))) << "start disc";
  EXPECT_TRUE(isWhite(pixelAt(img, layout_, {500.0, 850.0}))) << "end square";
  EXPECT_FALSE(anyNear(img, layout_, {500.0, 850.0}, 4, isGreen)) << "start not at the north end";
  for (const double y : {300.0, 500.0, 700.0}) {
    EXPECT_TRUE(anyNear(img, layout_, {500.0, y}, 1, isBlack)) << "true track at y = " << y;
    EXPECT_FALSE(anyNear(img, layout_, {505.0, y}, 1, isBlack)) << "a thin line: 5 m = 5 px off";
  }
}

TEST_F(TrackFigure, GivenBathymetryRowZeroNorthWhenDrawnThenNorthDeepIsDarkAndLandGrey) {
  const cv::Mat img = drawAndRead();
  ASSERT_FALSE(img.empty());
  const int deep = luminance(pixelAt(img, layout_, {250.0, 800.0}));
  const int shallow = luminance(pixelAt(img, layout_, {250.0, 200.0}));
  EXPECT_LT(deep + 80, shallow) << "deep (north) darker than shallow (south)";
  const cv::Vec3b land = pixelAt(img, layout_, {50.0, 50.0});
  EXPECT_EQ(land, cv::Vec3b(170, 170, 170)) << "south-west land patch";
  const cv::Vec3b north_west = pixelAt(img, layout_, {50.0, 950.0});
  EXPECT_NE(north_west, cv::Vec3b(170, 170, 170)) << "land is not in the north-west";
}

TEST_F(TrackFigure, GivenEstimatedTrackWhenDrawnThenDashedMagenta) {
  const cv::Mat img = drawAndRead();
  ASSERT_FALSE(img.empty());
  int on = 0;
  int off = 0;
  for (double y = 200.0; y <= 800.0; y += 2.0) {
    (anyNear(img, layout_, {700.0, y}, 1, isMagenta) ? on : off) += 1;
  }
  EXPECT_GT(on, 100) << "mostly drawn";
  EXPECT_GT(off, 40) << "with gaps: dashed";
}

TEST_F(TrackFigure, GivenADriftCorrectionWhenDrawnThenTheCorrectedTrackDashedCyanOnlyThen) {
  // Drift estimation: the position the behavior used, 100 m east of the estimate.
  const cv::Mat corrected = drawAndRead(100.0);
  ASSERT_FALSE(corrected.empty());
  int on = 0;
  for (double y = 200.0; y <= 800.0; y += 2.0) {
    if (anyNear(corrected, layout_, {800.0, y}, 1, isCyan)) ++on;
  }
  EXPECT_GT(on, 100) << "the corrected track drawn";
  EXPECT_LT(on, 300) << "dashed";
  // Without a correction (the corrected position is the estimate) no cyan track at all.
  const cv::Mat plain = drawAndRead(0.0);
  int cyan = 0;
  for (int y = 0; y < plain.rows; ++y) {
    for (int x = 0; x < plain.cols; ++x) {
      if (isCyan(plain.at<cv::Vec3b>(y, x))) ++cyan;
    }
  }
  EXPECT_EQ(cyan, 0);
}

TEST_F(TrackFigure, GivenOnlyEstimatedTrackWhenDrawnThenNoTrueTrackAndStartAtEstimate) {
  options_.show_true_track = false;
  const cv::Mat img = drawAndRead();
  ASSERT_FALSE(img.empty());
  EXPECT_FALSE(anyNear(img, layout_, {500.0, 500.0}, 2, isBlack));
  EXPECT_TRUE(isGreen(pixelAt(img, layout_, {700.0, 150.0})));
}

TEST_F(TrackFigure, GivenMissingFolderWhenDrawnThenErrorNamesPath) {
  const std::string bad = scratchDir() + "/missing/track.png";
  std::string error;
  EXPECT_FALSE(drawTrackFigure(bad, northDeepBathymetry(), kZone, kContour, northboundRecord(),
                               options_, &error));
  EXPECT_NE(error.find(bad), std::string::npos) << error;
}

TEST_F(TrackFigure, GivenUnknownImageExtensionWhenDrawnThenErrorNotException) {
  const std::string bad = scratchDir() + "/track.not_an_image_format";
  std::string error;
  EXPECT_FALSE(drawTrackFigure(bad, northDeepBathymetry(), kZone, kContour, northboundRecord(),
                               options_, &error));
  EXPECT_NE(error.find(bad), std::string::npos) << error;
}

TEST(DrawTrackFigure, GivenNothingToDrawWhenDrawnThenError) {
  std::string error;
  const std::string path = scratchDir() + "/empty.png";
  EXPECT_FALSE(drawTrackFigure(path, sim::Bathymetry{}, core::Box2{}, {}, MissionRecord{},
                               TrackFigureOptions{}, &error));
  EXPECT_NE(error.find(path), std::string::npos) << error;
}

TEST(DrawTrackFigure, GivenEmptyBathymetryWhenDrawnThenViewFromZoneAndTrack) {
  const std::string path = scratchDir() + "/no_world.png";
  std::string error;
  ASSERT_TRUE(drawTrackFigure(path, sim::Bathymetry{}, kZone, {}, northboundRecord(),
                              TrackFigureOptions{}, &error))
      << error;
  const cv::Mat img = cv::imread(path, cv::IMREAD_COLOR);
  FigureLayout l;
  ASSERT_TRUE(figureLayout(kZone, 1000, &l));  // the track lies inside the zone
  ASSERT_EQ(img.cols, l.image_width_px);
  ASSERT_EQ(img.rows, l.image_height_px);
  EXPECT_TRUE(anyNear(img, l, {500.0, 500.0}, 1, isBlack));
}

// ---------------------------------------------------------------------------
// Map figures.
// ---------------------------------------------------------------------------

// 200 x 100 cells of 10 m over [0, 2000] x [0, 1000] (5 px cells: no symbols).
core::FeatureMaps testMaps(double cell_m = 10.0) {
  core::FeatureMaps maps;
  maps.init(core::GridGeometry(core::Box2{0.0, 0.0, 2000.0, 1000.0}, cell_m));
  const core::GridGeometry& g = maps.geometry();
  core::Cell c;
  // A row of visited cells in the south, feature cells in the north.
  for (double x = 500.0; x <= 1500.0; x += cell_m) {
    EXPECT_TRUE(g.cellAt({x, 105.0}, &c));
    maps.markVisited(c);
    EXPECT_TRUE(g.cellAt({x, 905.0}, &c));
    maps.markVisited(c);
    maps.markFeature(c);
  }
  return maps;
}

int cellIndexAt(const core::FeatureMaps& maps, const core::Point2& p) {
  core::Cell c;
  EXPECT_TRUE(maps.geometry().cellAt(p, &c));
  return maps.geometry().index(c);
}

cv::Mat drawMap(const core::FeatureMaps& maps, MapFigureKind kind,
                const std::vector<int>& candidates, FigureLayout* layout) {
  const core::Box2 zone{0.0, 0.0, 2000.0, 1000.0};
  const std::string path = scratchDir() + "/map.png";
  std::string error;
  EXPECT_TRUE(drawMapFigure(path, maps, kind, zone, "Feature map", candidates, &error)) << error;
  EXPECT_TRUE(figureLayout(mapFigureView(maps, zone), 1000, layout));
  return cv::imread(path, cv::IMREAD_COLOR);
}

TEST(DrawMapFigure, GivenOverlayWhenDrawnThenGreyVisitsRedFeaturesBlueCandidatesNorthUp) {
  const core::FeatureMaps maps = testMaps();
  const std::vector<int> candidates = {cellIndexAt(maps, {1005.0, 925.0}), -5, 1000000};
  FigureLayout l;
  const cv::Mat img = drawMap(maps, MapFigureKind::kOverlay, candidates, &l);
  ASSERT_FALSE(img.empty());
  EXPECT_EQ(img.cols, l.image_width_px);
  EXPECT_EQ(img.rows, l.image_height_px);
  EXPECT_TRUE(isRed(pixelAt(img, l, {1005.0, 905.0}))) << "feature cell in the north";
  EXPECT_FALSE(isRed(pixelAt(img, l, {1005.0, 105.0}))) << "no feature in the south";
  const cv::Vec3b visited = pixelAt(img, l, {1005.0, 105.0});
  EXPECT_EQ(visited, cv::Vec3b(200, 200, 200)) << "visited cell grey";
  EXPECT_TRUE(isBlue(pixelAt(img, l, {1005.0, 925.0}))) << "candidate";
  EXPECT_TRUE(isWhite(pixelAt(img, l, {1005.0, 505.0}))) << "unvisited, not a candidate";
}

TEST(DrawMapFigure, GivenFeatureKindWhenDrawnThenVisitedCellsNotShown) {
  const core::FeatureMaps maps = testMaps();
  FigureLayout l;
  const cv::Mat img = drawMap(maps, MapFigureKind::kFeature, {}, &l);
  ASSERT_FALSE(img.empty());
  EXPECT_TRUE(isRed(pixelAt(img, l, {705.0, 905.0})));
  EXPECT_TRUE(isWhite(pixelAt(img, l, {705.0, 105.0})));
}

TEST(DrawMapFigure, GivenVisitationKindWhenDrawnThenFeatureCellsGreyNotRed) {
  core::FeatureMaps maps = testMaps();
  core::Cell busy;
  ASSERT_TRUE(maps.geometry().cellAt({505.0, 105.0}, &busy));
  for (int i = 0; i < 30; ++i) maps.markVisited(busy);
  FigureLayout l;
  const cv::Mat img = drawMap(maps, MapFigureKind::kVisitation, {}, &l);
  ASSERT_FALSE(img.empty());
  const cv::Vec3b feature_cell = pixelAt(img, l, {705.0, 905.0});
  EXPECT_FALSE(isRed(feature_cell));
  EXPECT_EQ(feature_cell[0], feature_cell[2]) << "grey";
  EXPECT_LT(feature_cell[0], 230);
  const int once = pixelAt(img, l, {705.0, 105.0})[0];
  const int many = pixelAt(img, l, {505.0, 105.0})[0];
  EXPECT_LT(many + 100, once) << "a much revisited cell is darker";
}

TEST(DrawMapFigure, GivenLargeCellsWhenDrawnThenPaperSymbols) {
  const core::FeatureMaps maps = testMaps(50.0);  // 25 px cells
  FigureLayout l;
  const cv::Mat img = drawMap(maps, MapFigureKind::kOverlay, {}, &l);
  ASSERT_FALSE(img.empty());
  core::Cell c;
  ASSERT_TRUE(maps.geometry().cellAt({1025.0, 925.0}, &c));
  const core::Point2 centre = maps.geometry().cellCentre(c);
  EXPECT_TRUE(anyNear(img, l, centre, 1, isBlack)) << "'+' on a feature cell";
  EXPECT_TRUE(isRed(pixelAt(img, l, centre + core::Point2{6.0, 6.0})));
}

TEST(DrawMapFigure, GivenUninitialisedMapsOrMissingFolderWhenDrawnThenError) {
  std::string error;
  const std::string dir = scratchDir();
  EXPECT_FALSE(drawMapFigure(dir + "/a.png", core::FeatureMaps{}, MapFigureKind::kOverlay,
                             core::Box2{0.0, 0.0, 10.0, 10.0}, "", {}, &error));
  EXPECT_NE(error.find(dir + "/a.png"), std::string::npos) << error;
  const std::string bad = dir + "/missing/map.png";
  EXPECT_FALSE(drawMapFigure(bad, testMaps(), MapFigureKind::kFeature,
                             core::Box2{0.0, 0.0, 2000.0, 1000.0}, "", {}, &error));
  EXPECT_NE(error.find(bad), std::string::npos) << error;
}

// ---------------------------------------------------------------------------
// Coverage figure.
// ---------------------------------------------------------------------------

TEST(DrawCoverageFigure, GivenEachKindOfCellWhenDrawnThenItsColourWhereItIs) {
  const core::Box2 zone{0.0, 0.0, 2000.0, 1000.0};
  const core::GridGeometry g(zone, 10.0);
  const auto n = static_cast<std::size_t>(g.cellCount());
  std::vector<std::uint8_t> contour(n, 0);
  std::vector<std::uint8_t> features(n, 0);
  std::vector<std::uint8_t> crossed(n, 0);
  const auto at = [&](const core::Point2& p) {
    core::Cell c;
    EXPECT_TRUE(g.cellAt(p, &c));
    return static_cast<std::size_t>(g.index(c));
  };
  const core::Point2 mapped(505.0, 505.0);
  const core::Point2 missed_crossed(1005.0, 505.0);
  const core::Point2 missed(1505.0, 505.0);
  const core::Point2 off(505.0, 805.0);
  contour[at(mapped)] = 1;
  features[at(mapped)] = 1;
  contour[at(missed_crossed)] = 1;
  crossed[at(missed_crossed)] = 1;
  contour[at(missed)] = 1;
  features[at(off)] = 1;
  const std::string path = scratchDir() + "/coverage.png";
  std::string error;
  ASSERT_TRUE(drawCoverageFigure(path, g, contour, features, crossed, {}, zone, "coverage", &error))
      << error;
  core::FeatureMaps maps;
  maps.init(g);
  FigureLayout l;
  ASSERT_TRUE(figureLayout(mapFigureView(maps, zone), 1000, &l));
  const cv::Mat img = cv::imread(path, cv::IMREAD_COLOR);
  ASSERT_FALSE(img.empty());
  EXPECT_EQ(pixelAt(img, l, mapped), cv::Vec3b(0, 190, 0)) << "mapped: green";
  EXPECT_EQ(pixelAt(img, l, missed_crossed), cv::Vec3b(0, 140, 255)) << "crossed: orange";
  EXPECT_EQ(pixelAt(img, l, missed), cv::Vec3b(200, 60, 150)) << "never crossed: purple";
  EXPECT_TRUE(isRed(pixelAt(img, l, off))) << "detection off the contour";
  EXPECT_TRUE(isWhite(pixelAt(img, l, {1505.0, 805.0})));
  // Short layers are an error naming the file, not a crash.
  EXPECT_FALSE(drawCoverageFigure(path, g, std::vector<std::uint8_t>(3, 0), features, {}, {}, zone,
                                  "", &error));
  EXPECT_NE(error.find(path), std::string::npos) << error;
}

// ---------------------------------------------------------------------------
// Contour figure.
// ---------------------------------------------------------------------------

TEST(DrawContourFigure, GivenTrueAndEstimatedContoursWhenDrawnThenRedAndBlueWhereTheyAre) {
  const std::vector<sim::Polyline> truth = {
      {{300.0, 300.0}, {700.0, 300.0}, {700.0, 700.0}, {300.0, 700.0}, {300.0, 300.0}}};
  std::vector<sim::Polyline> estimated = truth;
  for (auto& p : estimated[0]) p += core::Point2{60.0, 40.0};  // drifted
  const std::string path = scratchDir() + "/contour.png";
  std::string error;
  ASSERT_TRUE(drawContourFigure(path, estimated, truth, kZone, "Estimated contour", &error))
      << error;
  const cv::Mat img = cv::imread(path, cv::IMREAD_COLOR);
  FigureLayout l;
  ASSERT_TRUE(figureLayout(contourFigureView(estimated, truth, kZone), 1000, &l));
  ASSERT_EQ(img.cols, l.image_width_px);
  ASSERT_EQ(img.rows, l.image_height_px);
  EXPECT_TRUE(isRed(pixelAt(img, l, {500.0, 300.0}))) << "true south edge";
  EXPECT_TRUE(isRed(pixelAt(img, l, {300.0, 500.0}))) << "true west edge";
  EXPECT_TRUE(isBlue(pixelAt(img, l, {560.0, 340.0}))) << "estimated south edge";
  EXPECT_TRUE(isBlue(pixelAt(img, l, {560.0, 740.0}))) << "estimated north edge";
  EXPECT_TRUE(isWhite(pixelAt(img, l, {500.0, 500.0})));
  EXPECT_TRUE(anyNear(img, l, {500.0, 100.0}, 1, isBlack)) << "zone south edge inside the view";
}

TEST(DrawContourFigure, GivenEstimateOutsideZoneWhenViewedThenViewGrowsWithMargin) {
  const std::vector<sim::Polyline> estimated = {{{-200.0, 500.0}, {-100.0, 1200.0}}};
  const core::Box2 v = contourFigureView(estimated, {}, kZone);
  // Content [-200, 900] x [100, 1200]: 1100 m, margin 5% = 55 m.
  EXPECT_DOUBLE_EQ(v.west_m, -255.0);
  EXPECT_DOUBLE_EQ(v.north_m, 1255.0);
  EXPECT_DOUBLE_EQ(v.east_m, 955.0);
  EXPECT_DOUBLE_EQ(v.south_m, 45.0);
  EXPECT_FALSE(figureLayout(contourFigureView({}, {}, core::Box2{}), 1000, nullptr));
  const core::Box2 empty = contourFigureView({}, {}, core::Box2{});
  EXPECT_FALSE(empty.west_m < empty.east_m) << "nothing to show: not a valid box";
}

TEST(DrawContourFigure, GivenNothingOrMissingFolderWhenDrawnThenError) {
  std::string error;
  const std::string dir = scratchDir();
  EXPECT_FALSE(drawContourFigure(dir + "/c.png", {}, {}, core::Box2{}, "", &error));
  EXPECT_NE(error.find(dir + "/c.png"), std::string::npos) << error;
  const std::string bad = dir + "/missing/c.png";
  EXPECT_FALSE(drawContourFigure(bad, {}, {}, kZone, "", &error));
  EXPECT_NE(error.find(bad), std::string::npos) << error;
}

}  // namespace
}  // namespace trench_finder::mission
