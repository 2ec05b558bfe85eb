// Loaders on the real samples in ../shared/data (skipped when the samples are absent): rectangles
// per file, the NaN rectangle skipped, Jacquard's angle convention (a ground-truth grasp drawn on
// the image lies across the object), the attempts of a simulated scene, splits, and training views
// with both kinds of quality label.

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <opencv2/imgproc.hpp>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <set>

#include "model/dataset_split.h"
#include "model/grasp_dataset.h"
#include "model/training_example.h"
#include "tests/support/test_support.h"

namespace nasgrasp {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;
using nasgrasp::testing::ErrorOf;

// The real samples: $NASGRASP_SHARED_DATA, else ../shared/data beside the checkout, else the
// workplace's /work/shared/data.
fs::path SamplesRoot() {
  if (const char* env = std::getenv("NASGRASP_SHARED_DATA")) return env;
  const fs::path beside = fs::path(NASGRASP_SOURCE_ROOT) / ".." / "shared" / "data";
  return fs::exists(beside) ? beside : fs::path("/work/shared/data");
}
const fs::path kData = SamplesRoot();

#define REQUIRE_SAMPLES(sub)                                              \
  if (!fs::exists(kData / sub)) GTEST_SKIP() << "no samples in " << (kData / sub)

int CountLines(const fs::path& path) {
  std::ifstream file(path);
  std::string line;
  int n = 0;
  while (std::getline(file, line)) n += line.find_first_not_of(" \r\t") != std::string::npos;
  return n;
}

TEST(CornellLoaderTest, RectanglesPerFileAndTheNanOneSkipped) {
  REQUIRE_SAMPLES("cornell");
  const auto refs = IndexDataset("cornell:" + (kData / "cornell").string());
  EXPECT_EQ(refs.size(), 11u);
  for (const auto& ref : refs) {
    int skipped = -1;
    const auto rects = ReadCornellRectangles(ref.grasps_path, &skipped);
    EXPECT_EQ(static_cast<int>(rects.size()) + skipped, CountLines(ref.grasps_path) / 4) << ref.id;
    for (const auto& r : rects) {
      EXPECT_TRUE(std::isfinite(r.u) && std::isfinite(r.angle_rad)) << ref.id;
      EXPECT_GT(r.opening_px, 5.0) << ref.id;
    }
    if (ref.id == "pcd0165") {
      EXPECT_GE(skipped, 1);  // the sample's NaN rectangle
      EXPECT_GT(rects.size(), 0u);
    } else {
      EXPECT_EQ(skipped, 0) << ref.id;
    }
  }
  const GraspSample s = LoadSample(refs.front());
  EXPECT_EQ(s.rgb.size(), cv::Size(640, 480));
  EXPECT_EQ(s.depth.type(), CV_32FC1);
  double lo, hi;
  cv::minMaxLoc(s.depth, &lo, &hi);
  EXPECT_GT(hi, 0.3);  // metres
  EXPECT_LT(hi, 3.0);
}

TEST(CornellLoaderTest, PointCloudBecomesDepthAndBadFilesNameThemselves) {
  const fs::path dir = fs::temp_directory_path() / "nasgrasp_pcd_test";
  fs::create_directories(dir);
  {
    std::ofstream pcd(dir / "pcd0001.txt");
    pcd << "# .PCD v.7\nFIELDS x y z rgb index\nSIZE 4 4 4 4 4\nPOINTS 2\nDATA ascii\n";
    pcd << "0 0 600 0 0\n300 400 0 0 645\n";  // range 600 mm at (0,0); 500 mm at row 1, col 5
  }
  const cv::Mat depth = ReadCornellPointCloud((dir / "pcd0001.txt").string());
  EXPECT_FLOAT_EQ(depth.at<float>(0, 0), 0.6f);
  EXPECT_FLOAT_EQ(depth.at<float>(1, 5), 0.5f);
  EXPECT_EQ(cv::countNonZero(depth), 2);
  {
    std::ofstream bad(dir / "pcd0002cpos.txt");
    bad << "1 2\r\n3 x\r\n";
  }
  EXPECT_THAT(ErrorOf([&] { ReadCornellRectangles((dir / "pcd0002cpos.txt").string()); }),
              HasSubstr("pcd0002cpos.txt:2"));
  EXPECT_THAT(ErrorOf([&] { IndexDataset("cornell:/no/such/dir"); }), HasSubstr("/no/such/dir"));
  EXPECT_THAT(ErrorOf([&] { IndexDataset("kitti:/tmp"); }), HasSubstr("valid: cornell, jacquard, sim"));
}

// Counts grasps whose centre is on the object and whose jaw positions (half the opening out
// along the closing line, plus a margin) are both off it; only grasps for which the mirrored
// angle differs by more than 40 degrees count, so the two conventions can be told apart.
void CountAcross(const GraspSample& s, int* right, int* mirrored, int* counted) {
  auto on = [&](double u, double v) {
    const int iu = static_cast<int>(std::lround(u)), iv = static_cast<int>(std::lround(v));
    return iu >= 0 && iv >= 0 && iu < s.mask.cols && iv < s.mask.rows && s.mask.at<uchar>(iv, iu) > 0;
  };
  auto across = [&](const GraspRectangle& g, double a) {
    const double du = std::cos(a), dv = -std::sin(a), reach = g.opening_px / 2 + 4;
    return on(g.u, g.v) && !on(g.u + reach * du, g.v + reach * dv) && !on(g.u - reach * du, g.v - reach * dv);
  };
  for (const auto& g : s.positives) {
    if (GraspAngleDifference(g.angle_rad, -g.angle_rad) < 40 * M_PI / 180) continue;
    ++*counted;
    *right += across(g, g.angle_rad);
    *mirrored += across(g, -g.angle_rad);
  }
}

TEST(JacquardLoaderTest, GraspsLieAcrossTheObjectMask) {
  REQUIRE_SAMPLES("jacquard");
  const auto refs = IndexDataset("jacquard:" + (kData / "jacquard").string());
  EXPECT_EQ(refs.size(), 8u);
  std::set<std::string> objects;
  int right = 0, mirrored = 0, counted = 0;
  for (const auto& ref : refs) {
    objects.insert(ref.object);
    const GraspSample s = LoadSample(ref);
    ASSERT_FALSE(s.mask.empty());
    EXPECT_EQ(static_cast<int>(s.positives.size()), CountLines(ref.grasps_path)) << ref.id;
    CountAcross(s, &right, &mirrored, &counted);
  }
  ASSERT_GT(counted, 50);
  EXPECT_GT(right, 0.8 * counted) << right << " of " << counted;
  EXPECT_LT(mirrored, 0.5 * counted) << mirrored << " of " << counted;
  EXPECT_EQ(objects.size(), 2u);
  // Stereo depth marks invalid pixels -1: loaded as holes (0).
  const auto stereo = IndexDataset("jacquard:" + (kData / "jacquard").string(), "stereo");
  const GraspSample s = LoadSample(stereo.front());
  double lo, hi;
  cv::minMaxLoc(s.depth, &lo, &hi);
  EXPECT_GE(lo, 0.0);
}

TEST(JacquardLoaderTest, WrittenGraspsReadBack) {
  const fs::path path = fs::temp_directory_path() / "nasgrasp_jacquard_grasps.txt";
  const std::vector<GraspRectangle> grasps{{10.5, 20.25, 0.3, 40, 12}, {100, 50, -1.2, 30, 10}};
  WriteJacquardGrasps(path.string(), grasps);
  const auto back = ReadJacquardGrasps(path.string());
  ASSERT_EQ(back.size(), 2u);
  for (int i = 0; i < 2; ++i) {
    EXPECT_NEAR(back[i].u, grasps[i].u, 1e-4);
    EXPECT_NEAR(back[i].angle_rad, grasps[i].angle_rad, 1e-5);
    EXPECT_NEAR(back[i].opening_px, grasps[i].opening_px, 1e-4);
  }
}

TEST(DatasetSplitTest, ObjectWiseFoldsNeverShareAnObject) {
  std::vector<GraspSampleRef> refs;
  for (int i = 0; i < 30; ++i) {
    GraspSampleRef r;
    r.id = "s" + std::to_string(i);
    r.object = "o" + std::to_string(i % 7);
    refs.push_back(r);
  }
  std::set<int> tested;
  for (int fold = 0; fold < 5; ++fold) {
    const Split split = MakeSplit(refs, {"object", 5, fold, 3});
    std::set<std::string> train_objects;
    for (int i : split.train) train_objects.insert(refs[i].object);
    for (int i : split.test) {
      EXPECT_EQ(train_objects.count(refs[i].object), 0u);
      EXPECT_TRUE(tested.insert(i).second);  // every sample tested exactly once over the folds
    }
    EXPECT_EQ(split.train.size() + split.test.size(), refs.size());
  }
  EXPECT_EQ(tested.size(), refs.size());
  EXPECT_EQ(MakeSplit(refs, {"image", 5, 2, 9}).test, MakeSplit(refs, {"image", 5, 2, 9}).test);
  EXPECT_THAT(ErrorOf([&] { MakeSplit(refs, {"object", 8, 0, 0}); }), HasSubstr("7 objects cannot fill 8 folds"));
  EXPECT_THAT(ErrorOf([&] { SplitSpec::Parse("scene:5"); }), HasSubstr("valid: image, object"));
}

TEST(TrainingExampleTest, TargetsSitOnTheRotatedGrasps) {
  GraspSample s;
  s.rgb = cv::Mat(300, 300, CV_8UC3, cv::Scalar(100, 100, 100));
  s.depth = cv::Mat(300, 300, CV_32FC1, cv::Scalar(0.7f));
  s.positives = {{150, 150, 0.0, 60, 20}};
  ExampleConfig config;
  config.augment.enabled = true;
  config.augment.max_shift_fraction = 0.0;
  config.augment.min_zoom = config.augment.max_zoom = 1.0;
  std::mt19937_64 rng(4);
  ArchSpec spec;
  const TrainingExample ex = MakeExample(s, spec, config, &rng);
  ASSERT_EQ(ex.positives.size(), 1u);
  EXPECT_NEAR(ex.positives[0].u, 111.5, 1e-6);  // the crop centre
  EXPECT_NEAR(ex.positives[0].opening_px, 60, 1e-9);
  const double angle = ex.positives[0].angle_rad;
  auto target = ex.target.accessor<float, 3>();
  EXPECT_FLOAT_EQ(target[0][111][111], 1.0f);
  EXPECT_NEAR(target[1][111][111], std::cos(2 * angle), 1e-5);
  EXPECT_NEAR(target[2][111][111], std::sin(2 * angle), 1e-5);
  EXPECT_NEAR(target[3][111][111], 60.0 / 150.0, 1e-5);
  EXPECT_FLOAT_EQ(target[0][5][5], 0.0f);
  EXPECT_EQ(ex.input.size(0), 4);
}

TEST(TrainingExampleTest, SuccessRateIsTheFractionOfTheCandidatesOverAPixelThatSucceeded) {
  // Two positives and one failure on the same spot, at closing angles 0 and 90 degrees and
  // openings 30 and 90 px: the spot holds 2/3, the angle and width are the positives' means.
  const std::vector<GraspRectangle> positives{{50, 50, 0.0, 30, 10}, {50, 50, M_PI / 2, 90, 10}};
  const std::vector<GraspRectangle> failures{{50, 50, 0.0, 30, 10}, {80, 80, 0.0, 30, 10}};
  const torch::Tensor rate_maps = DrawTargets(positives, failures, 100, 150.0, QualityLabel::kSuccessRate);
  const auto rate = rate_maps.accessor<float, 3>();
  EXPECT_NEAR(rate[0][50][50], 2.0 / 3.0, 1e-6);
  EXPECT_NEAR(rate[1][50][50], 0.0, 1e-6);               // mean of cos 0 and cos 180 degrees
  EXPECT_NEAR(rate[3][50][50], 60.0 / 150.0, 1e-6);      // mean of 30 and 90 px
  EXPECT_FLOAT_EQ(rate[0][80][80], 0.0f);                // a failure alone
  EXPECT_FLOAT_EQ(rate[0][5][5], 0.0f);                  // never tried
  // The second positive alone (its rectangle is 90 px long, the first only 30: the middle third
  // of each along its closing line, here v for 90 degrees).
  EXPECT_FLOAT_EQ(rate[0][50 - 12][50], 1.0f);
  // The GG-CNN labels ignore the failures: the last positive drawn sets the angle and width.
  const torch::Tensor positive_maps = DrawTargets(positives, failures, 100, 150.0, QualityLabel::kPositives);
  const auto positive = positive_maps.accessor<float, 3>();
  EXPECT_FLOAT_EQ(positive[0][50][50], 1.0f);
  EXPECT_NEAR(positive[1][50][50], -1.0, 1e-6);
  EXPECT_FLOAT_EQ(positive[0][80][80], 0.0f);
  EXPECT_EQ(ParseQualityLabel(QualityLabelName(QualityLabel::kSuccessRate)), QualityLabel::kSuccessRate);
  EXPECT_THAT(ErrorOf([] { ParseQualityLabel("rate"); }), HasSubstr("valid: positives, success-rate"));
}

TEST(SimLoaderTest, AttemptFailuresAreTheFailedAndRejectedCandidates) {
  const fs::path path = fs::temp_directory_path() / "nasgrasp_attempts.csv";
  {
    std::ofstream f(path);
    f << "u,v,angle_rad,opening_px,jaw_px,target,retest,outcome,reason,lift_m,detail\n"
      << "10.00,20.00,0.50000,60.00,25.00,0,0,success,none,0.0600,lifted 0.060 m\n"
      << "11.00,21.00,0.25000,61.00,25.00,0,0,failure,slipped,0.0100,the object rose only 0.010 m\n"
      << "12.00,22.00,-0.2500,62.00,25.00,0,0,failure,none,0.0000,a finger would come down on a surface 9 mm high\n";
  }
  const auto failures = ReadAttemptFailures(path.string());
  ASSERT_EQ(failures.size(), 2u);
  EXPECT_DOUBLE_EQ(failures[0].u, 11.0);
  EXPECT_DOUBLE_EQ(failures[0].angle_rad, 0.25);  // already in the project's convention
  EXPECT_DOUBLE_EQ(failures[1].opening_px, 62.0);
  // The one reader `dataset stats` counts with: outcome, reason, executed or not.
  const auto rows = ReadAttempts(path.string());
  ASSERT_EQ(rows.size(), 3u);
  EXPECT_EQ(rows[0].outcome, "success");
  EXPECT_EQ(rows[1].reason, "slipped");
  EXPECT_TRUE(rows[0].executed() && rows[1].executed());
  EXPECT_FALSE(rows[2].executed());  // rejected by the finger check
  {
    std::ofstream f(path, std::ios::app);
    f << "13.00,x,0.0,60.00,25.00,0,0,failure,missed,0.0,\n";
  }
  EXPECT_THAT(ErrorOf([&] { ReadAttemptFailures(path.string()); }), HasSubstr("nasgrasp_attempts.csv:5: not a number"));
  {
    std::ofstream f(path);
    f << "u,v,angle_rad,opening_px,jaw_px,target,retest,outcome,reason,lift_m,detail\n"
      << "13.00,20.0,0.0,60.00,25.00,0,0,lifted,none,0.0,\n";
  }
  EXPECT_THAT(ErrorOf([&] { ReadAttempts(path.string()); }), HasSubstr(":2: outcome must be success or failure"));
  {
    std::ofstream f(path);
    f << "u,v,angle_rad,opening_px,outcome\n";
  }
  EXPECT_THAT(ErrorOf([&] { ReadAttemptFailures(path.string()); }), HasSubstr(":1: no column 'jaw_px'"));
  fs::remove(path);
}

}  // namespace
}  // namespace nasgrasp
