#pragma once
// A detector in another process: `command:` in an experiment file. The command is started once
// (per worker) and spoken to in line-delimited JSON on its stdin and stdout (docs/detectors.md):
// each request names the frame's files (rgb.png, depth.tiff in float32 metres, camera.json) and
// the crop the networks would see; each reply is one line with the ranked grasps, in image
// pixels or in W. A child that crashes, hangs past the timeout or prints something that is not
// a reply fails that one request (Detect throws, the trial records `no_grasp` with the reason)
// and is started again for the next. A command that has answered none of its first
// kTriesBeforeGivingUp requests is broken, not unlucky: the run stops (DetectorNeverAnsweredError).

#include <memory>
#include <stdexcept>
#include <string>

#include "common/child_process.h"
#include "runner/trials/detector.h"

namespace nasgrasp {

/// The harness itself could not prepare a request (the frame files could not be written: a full
/// disk). Not the detector's failure: trials let it through instead of recording `no_grasp`.
class FrameFilesError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// A command detector that has answered none of its first requests (a typo, a missing script, a
/// crash at start-up). Every trial would be `no_grasp`: trials let it through and the run stops.
class DetectorNeverAnsweredError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct CommandDetectorConfig {
  std::string name;         ///< the experiment's name for it, for messages
  std::string command;      ///< run by /bin/sh -c
  std::string working_dir;  ///< where it runs ("" = the current folder)
  double timeout_s = 30.0;  ///< longest wait for one reply, the child's start-up included [s]
  int crop_size = 224;      ///< side of the crop named in each request [px]
  int top_k = 5;            ///< how many grasps the request asks for
};

class CommandDetector : public Detector {
 public:
  /// Makes a private scratch folder for the frame files; the child starts at the first request.
  /// @throws std::runtime_error when the scratch folder cannot be made.
  explicit CommandDetector(CommandDetectorConfig config);
  ~CommandDetector() override;  ///< stops the child, removes the scratch folder

  /// @throws std::runtime_error saying what went wrong (crash with its exit status and the last
  ///   lines of its stderr, timeout, a line that is not a reply, an invalid or out-of-image grasp);
  ///   FrameFilesError when the frame files cannot be written.
  Detection Detect(const RgbdFrame& frame, const CameraConfig& camera, bool want_cam) override;

  /// The children started so far (1 + restarts).
  int starts() const { return starts_; }

  /// Failed requests before any reply after which Detect throws DetectorNeverAnsweredError.
  static constexpr int kTriesBeforeGivingUp = 3;

 private:
  std::string Exchange(const std::string& request);  // one request, one reply line
  [[noreturn]] void FailAndRestart(const std::string& what);

  CommandDetectorConfig config_;
  std::string scratch_dir_;
  std::unique_ptr<ChildProcess> child_;
  long next_id_ = 1;
  int starts_ = 0;
  int replies_ = 0;             // requests answered with a reply (grasps or a reported error)
  int failures_before_reply_ = 0;
};

/// The grasps of one reply line, in image pixels: `grasps` as given, `grasps_world` (p_WT, yaw,
/// width) projected into the image through `camera`. @throws std::runtime_error for a reply that
/// is not a JSON object with the request's `id`, carries `error`, or has an invalid grasp or one
/// outside the image.
std::vector<PixelGrasp> ParseCommandReply(const std::string& line, long id, const CameraConfig& camera);

}  // namespace nasgrasp
