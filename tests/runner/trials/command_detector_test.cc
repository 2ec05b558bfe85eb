// A detector in another process: the protocol's replies parsed and checked, and children that
// crash, hang or print garbage failing one request each (with the reason) and being started again
// for the next; a command that has never answered gives up after its first few tries. The child
// scripts are small Python programs written here (the standard library only).

#include "runner/trials/command_detector.h"

#include <gtest/gtest.h>

#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>

#include "tests/support/test_support.h"

namespace nasgrasp {
namespace {

namespace fs = std::filesystem;
using testing::ErrorOf;

// A flat table 0.70 m below the default camera with a 4 cm square block on it.
RgbdFrame BlockFrame() {
  RgbdFrame frame;
  frame.width = 640;
  frame.height = 480;
  frame.rgb.assign(640 * 480 * 3, 120);
  frame.depth.assign(640 * 480, 0.70f);
  for (int v = 220; v < 260; ++v) {
    for (int u = 300; u < 340; ++u) frame.depth[v * 640 + u] = 0.66f;
  }
  return frame;
}

// A child that answers every request with one grasp at the crop's centre, except as `quirk`
// says for request `bad_id`: crash (exit 3 after a line on stderr), sleep, garbage, error,
// outside (a grasp off the image).
std::string Script(const std::string& quirk, int bad_id) {
  const fs::path path =
      fs::temp_directory_path() / ("nasgrasp_child_" + quirk + "_" + std::to_string(getpid()) + ".py");
  std::ofstream(path) << "import json, sys, time\n"
                         "for line in sys.stdin:\n"
                         "    r = json.loads(line)\n"
                         "    c = r['crop']\n"
                         "    g = {'u': c['u0'] + c['size'] / 2, 'v': c['v0'] + c['size'] / 2, 'angle_rad': 0.5,\n"
                         "         'opening_px': 60, 'quality': 0.9}\n"
                         "    if r['id'] == "
                      << bad_id << ":\n"
                      << "        quirk = '" << quirk << "'\n"
                      << "        if quirk == 'crash':\n"
                         "            print('Traceback: boom', file=sys.stderr); sys.stderr.flush(); sys.exit(3)\n"
                         "        if quirk == 'sleep': time.sleep(30)\n"
                         "        if quirk == 'garbage': print('hello, I am not JSON', flush=True); continue\n"
                         "        if quirk == 'error': print(json.dumps({'id': r['id'], 'error': 'no object'}), flush=True); continue\n"
                         "        if quirk == 'outside': g['u'] = 700\n"
                         "    print(json.dumps({'id': r['id'], 'grasps': [g]}), flush=True)\n";
  return "/usr/bin/python3 " + path.string();
}

CommandDetectorConfig Config(const std::string& command) {
  CommandDetectorConfig config;
  config.command = command;
  config.timeout_s = 10.0;  // Python's start-up included, on a loaded 2-core machine
  return config;
}

TEST(CommandDetector, AnswersFromOneLongLivedChild) {
  CommandDetector detector(Config(Script("none", 0)));
  const CameraConfig camera;
  for (int k = 0; k < 3; ++k) {
    const Detection d = detector.Detect(BlockFrame(), camera, false);
    ASSERT_EQ(d.grasps.size(), 1u);
    EXPECT_NEAR(d.grasps[0].u, d.crop.u0 + d.crop.size / 2.0, 1e-9);
    EXPECT_NEAR(d.grasps[0].angle_rad, 0.5, 1e-12);
    EXPECT_NEAR(d.grasps[0].jaw_px, 30.0, 1e-12);  // half the opening when not given
  }
  EXPECT_EQ(detector.starts(), 1);
}

struct Fault {
  const char* quirk;
  const char* message;
  int starts;  // children started over the four requests
};

void PrintTo(const Fault& f, std::ostream* os) { *os << f.quirk; }

class CommandFaults : public ::testing::TestWithParam<Fault> {};

TEST_P(CommandFaults, FailOneRequestAndTheNextOneWorks) {
  const Fault fault = GetParam();
  CommandDetector detector(Config(Script(fault.quirk, 3)));
  const CameraConfig camera;
  for (int id = 1; id <= 4; ++id) {
    const std::string error = ErrorOf([&] { detector.Detect(BlockFrame(), camera, false); });
    if (id == 3) {
      EXPECT_NE(error.find(fault.message), std::string::npos) << error;
    } else {
      EXPECT_EQ(error, "") << "request " << id;
    }
  }
  EXPECT_EQ(detector.starts(), fault.starts);
}

INSTANTIATE_TEST_SUITE_P(
    Quirks, CommandFaults,
    ::testing::Values(Fault{"crash", "ended before replying (exit status 3); its stderr ends: Traceback: boom", 2},
                      Fault{"sleep", "gave no reply within 10.0", 2},
                      Fault{"garbage", "the reply is not JSON: 'hello, I am not JSON'", 2},
                      Fault{"error", "the detector reported: \"no object\"", 1},
                      // u = 700 is the `outside` quirk's (Script); v = 239 the row it leaves, the crop centre's.
                      Fault{"outside", "grasp 0 at (700.0, 239.0) px is outside the 640 x 480 image", 1}),
    [](const ::testing::TestParamInfo<Fault>& info) { return std::string(info.param.quirk); });

TEST(CommandDetector, ACommandThatNeverAnswersStopsAfterItsFirstTries) {
  CommandDetectorConfig config = Config("/no/such/detector --flag");
  config.name = "mine";
  CommandDetector detector(config);
  const CameraConfig camera;
  for (int k = 1; k < CommandDetector::kTriesBeforeGivingUp; ++k) {  // a trial's failure, each
    try {
      detector.Detect(BlockFrame(), camera, false);
      ADD_FAILURE() << "request " << k << " answered";
    } catch (const DetectorNeverAnsweredError& e) {
      ADD_FAILURE() << "gave up at request " << k << ": " << e.what();
    } catch (const std::runtime_error& e) {
      EXPECT_NE(std::string(e.what()).find("exit status 127"), std::string::npos) << e.what();
    }
  }
  try {
    detector.Detect(BlockFrame(), camera, false);
    ADD_FAILURE() << "the last try answered";
  } catch (const DetectorNeverAnsweredError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("detector 'mine' answered none of its first 3 requests"), std::string::npos) << what;
    EXPECT_NE(what.find("exit status 127"), std::string::npos) << what;
  }
  EXPECT_EQ(detector.starts(), CommandDetector::kTriesBeforeGivingUp);
}

// Once it has answered, a child's crashes stay one trial's failure each, however many.
TEST(CommandDetector, ACommandThatHasAnsweredIsNeverGivenUp) {
  const std::string flag = (fs::temp_directory_path() / ("nasgrasp_answered_" + std::to_string(getpid()))).string();
  fs::remove(flag);
  // The first child answers request 1 and crashes on request 2; every later child exits at once.
  CommandDetector detector(
      Config("if [ -e " + flag + " ]; then exit 4; fi; touch " + flag + "; exec " + Script("crash", 2)));
  const CameraConfig camera;
  EXPECT_EQ(ErrorOf([&] { detector.Detect(BlockFrame(), camera, false); }), "");
  for (int k = 0; k < 2 * CommandDetector::kTriesBeforeGivingUp; ++k) {
    try {
      detector.Detect(BlockFrame(), camera, false);
      ADD_FAILURE() << "request " << k + 2 << " answered";
    } catch (const DetectorNeverAnsweredError& e) {
      ADD_FAILURE() << "gave up on a detector that had answered: " << e.what();
    } catch (const std::runtime_error& e) {
      EXPECT_NE(std::string(e.what()).find(k == 0 ? "exit status 3" : "exit status 4"), std::string::npos) << e.what();
    }
  }
  EXPECT_EQ(detector.starts(), 2 * CommandDetector::kTriesBeforeGivingUp);
  fs::remove(flag);
}

TEST(ParseCommandReply, PixelsAndWorldGrasps) {
  const CameraConfig camera;
  const auto pixels = ParseCommandReply(
      R"({"id": 7, "grasps": [{"u": 10, "v": 20, "angle_rad": 0.1, "opening_px": 30, "jaw_px": 12, "quality": 0.4}]})",
      7, camera);
  ASSERT_EQ(pixels.size(), 1u);
  EXPECT_EQ(pixels[0].jaw_px, 12);
  EXPECT_EQ(pixels[0].quality, 0.4);
  // Without `quality` the grasp has no score (NaN): the trial records none, calibration skips it.
  const auto unscored =
      ParseCommandReply(R"({"id": 8, "grasps": [{"u": 10, "v": 20, "angle_rad": 0.1, "opening_px": 30}]})", 8, camera);
  ASSERT_EQ(unscored.size(), 1u);
  EXPECT_TRUE(std::isnan(unscored[0].quality));
  // A grasp in W: the default camera looks down with image up = +X of W, so a closing line
  // along +X of W is +90 degrees in the image.
  const Eigen::Vector3d p_WT(0.52, 0.03, 0.02);
  const auto world = ParseCommandReply(R"({"id": 1, "grasps_world": [{"p_WT": [0.52, 0.03, 0.02], "yaw_rad": 0.0,
                                           "width_m": 0.05}]})",
                                       1, camera);
  ASSERT_EQ(world.size(), 1u);
  const Eigen::Vector2d px = Project(camera.intrinsics, camera.X_WC.inverse() * p_WT);
  EXPECT_NEAR(world[0].u, px.x(), 1e-9);
  EXPECT_NEAR(world[0].v, px.y(), 1e-9);
  EXPECT_NEAR(world[0].angle_rad, M_PI / 2, 1e-9);
  const double depth = (camera.X_WC.inverse() * p_WT).z();
  EXPECT_NEAR(world[0].opening_px, 0.05 * camera.intrinsics.fx / depth, 1e-6);
}

TEST(ParseCommandReply, BadRepliesAreNamed) {
  const CameraConfig camera;
  auto error = [&](const std::string& line) { return ErrorOf([&] { ParseCommandReply(line, 2, camera); }); };
  EXPECT_NE(error("[1, 2]").find("not a JSON object"), std::string::npos);
  EXPECT_NE(error(R"({"id": 3, "grasps": []})").find("id is not the request's (2)"), std::string::npos);
  EXPECT_NE(error(R"({"id": 2})").find("no `grasps`"), std::string::npos);
  EXPECT_NE(error(R"({"id": 2, "grasps": [{"u": 1, "v": 2, "angle_rad": 0}]})").find("`opening_px` missing"),
            std::string::npos);
  EXPECT_NE(error(R"({"id": 2, "grasps": [{"u": 1, "v": 2, "angle_rad": 0, "opening_px": -3}]})")
                .find("opening must be positive"),
            std::string::npos);
  EXPECT_TRUE(ParseCommandReply(R"({"id": 2, "grasps": []})", 2, camera).empty());
}

}  // namespace
}  // namespace nasgrasp
