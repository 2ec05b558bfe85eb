// `nasgrasp detect`: run a model on an RGB-D image pair and write the grasps, an overlay with
// the top grasps drawn as rectangles, and a CAM overlay.

#include <torch/torch.h>

#include <filesystem>
#include <fstream>
#include <iostream>
#include <nlohmann/json.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "app/arg_parsing.h"
#include "app/commands.h"
#include "common/atomic_file.h"
#include "model/antipodal_detector.h"
#include "model/detect_in_crop.h"
#include "model/exported_network.h"
#include "model/cam.h"
#include "model/grasp_drawing.h"
#include "model/model_file.h"
#include "model/preprocess.h"
#include "experiments/experiment_file.h"
#include "runner/trials/command_detector.h"
#include "runner/trials/detector.h"
#include "runner/trials/grasp_depth_figure.h"
#include "runner/trials/pixel_grasp_command.h"
#include "sim/render/camera.h"
#include "sim/render/render_output.h"

namespace nasgrasp::app {
namespace {

struct DetectFlags {
  std::string model, detector, rgb, depth, camera, out, center, cam_layer, mask, depth_scaling;
  int object_id = -1;
  int crop = 224;
  int top_k = 5;
  bool json = false;
};

// What the network saw and said: its first input channel (grey: [0, 1] as is, another range
// stretched to it) and its quality map (JET, 0..1), both at the network's input size, beside each
// other in network_view.png.
void WriteNetworkView(const std::string& out_dir, const torch::Tensor& input, const GraspMaps& maps) {
  auto to8 = [](const torch::Tensor& t) {
    const auto c = t.squeeze().clamp(0.0, 1.0).mul(255.0).to(torch::kUInt8).contiguous();
    return cv::Mat(static_cast<int>(c.size(0)), static_cast<int>(c.size(1)), CV_8UC1, c.data_ptr<std::uint8_t>()).clone();
  };
  torch::Tensor channel = input.select(1, 0);
  const double lo = channel.min().item<double>(), hi = channel.max().item<double>();
  if (input.size(1) == 3 && lo >= -0.5 && hi <= 0.5) {
    channel = channel + 0.5;  // this project's RGB-only input: the red channel
  } else if (lo < 0.0 || hi > 1.0) {
    channel = (channel - lo) / std::max(1e-9, hi - lo);  // another network's scaling, stretched to show
  }
  cv::Mat first = to8(channel), quality = to8(maps.quality), first_bgr, quality_bgr, view;
  cv::cvtColor(first, first_bgr, cv::COLOR_GRAY2BGR);
  cv::applyColorMap(quality, quality_bgr, cv::COLORMAP_JET);
  cv::hconcat(first_bgr, quality_bgr, view);
  std::filesystem::create_directories(out_dir);
  WriteAtomically(out_dir + "/network_view.png", [&](const std::string& tmp) { return cv::imwrite(tmp, view); });
}

// --rgb and --depth, checked against each other. @throws naming the file or flag.
void ReadImages(const DetectFlags& flags, cv::Mat* rgb, cv::Mat* depth) {
  if (!flags.rgb.empty()) {
    const cv::Mat bgr = cv::imread(flags.rgb, cv::IMREAD_COLOR);
    if (bgr.empty()) throw std::runtime_error(flags.rgb + ": cannot read the RGB image");
    cv::cvtColor(bgr, *rgb, cv::COLOR_BGR2RGB);
  }
  if (!flags.depth.empty()) {
    *depth = cv::imread(flags.depth, cv::IMREAD_UNCHANGED);
    if (depth->empty() || depth->type() != CV_32FC1) {
      throw std::runtime_error(flags.depth + ": cannot read a float32 depth image (metres)");
    }
  }
  if (rgb->empty() && depth->empty()) throw std::invalid_argument("give --rgb and/or --depth");
  if (!rgb->empty() && !depth->empty() && rgb->size() != depth->size()) {
    throw std::invalid_argument("--rgb and --depth differ in size");
  }
}

// The crop: around --center U,V, around what stands out of the table (`object`, as the trials),
// or around the image centre.
CropBox CropFor(const DetectFlags& flags, const cv::Mat& any, const std::optional<CameraConfig>& camera,
                const RgbdFrame& frame) {
  double cu = (any.cols - 1) / 2.0, cv_ = (any.rows - 1) / 2.0;
  if (flags.center == "object") {  // as the trials crop: around what stands out of the table
    if (!camera || frame.depth.empty()) throw std::invalid_argument("--center object needs --camera and --depth");
    const Point2 c = ObjectCentre(frame, *camera);
    cu = c.u;
    cv_ = c.v;
  } else if (!flags.center.empty()) {
    const auto c = ParseNumberList("--center", flags.center, 2, "U,V (pixels) or `object`");
    cu = c[0];
    cv_ = c[1];
  }
  return CropAround(any.cols, any.rows, cu, cv_, flags.crop);
}

// cam.png (Grad-CAM over the crop on the overlay) and, with --mask, the CAM's share on the object.
void WriteCam(const DetectFlags& flags, GraspNetworkImpl& network, const torch::Tensor& input, const CropBox& crop,
              const cv::Size& image_size, const cv::Mat& overlay, nlohmann::json* out) {
  const std::string layer = flags.cam_layer.empty() ? network.LayerNames().back() : flags.cam_layer;
  const FloatImage cam = GradCam(network, input, layer);
  cv::Mat heat(cam.height, cam.width, CV_32FC1, const_cast<float*>(cam.data.data()));
  cv::Mat heat8, colour, base, crop_view = overlay(cv::Rect(crop.u0, crop.v0, crop.size, crop.size));
  heat.convertTo(heat8, CV_8U, 255.0);
  cv::applyColorMap(heat8, colour, cv::COLORMAP_JET);
  cv::resize(colour, colour, crop_view.size());
  cv::addWeighted(crop_view, 0.5, colour, 0.5, 0.0, base);
  WriteAtomically(flags.out + "/cam.png", [&](const std::string& tmp) { return cv::imwrite(tmp, base); });
  (*out)["cam_layer"] = layer;
  if (!flags.mask.empty()) {
    // How much of the CAM falls on the object: the mask cropped and resized like the input.
    const cv::Mat mask = cv::imread(flags.mask, cv::IMREAD_UNCHANGED);
    if (mask.empty() || mask.size() != image_size) {
      throw std::runtime_error(flags.mask + ": cannot read a mask of the image's size");
    }
    cv::Mat crop_mask, resized, ids;
    mask(cv::Rect(crop.u0, crop.v0, crop.size, crop.size)).convertTo(ids, CV_32S);
    crop_mask = flags.object_id >= 0 ? (ids == flags.object_id) : (ids > 1);
    cv::resize(crop_mask, resized, cv::Size(cam.width, cam.height), 0, 0, cv::INTER_NEAREST);
    std::vector<bool> on(resized.total());
    for (std::size_t i = 0; i < on.size(); ++i) on[i] = resized.data[i] != 0;
    (*out)["cam_object_fraction"] = CamObjectFraction(cam, on);
  }
}

// What the grasps are drawn on: the RGB image (BGR for OpenCV), or the depth as grey.
cv::Mat OverlayBase(const cv::Mat& rgb, const cv::Mat& depth) {
  cv::Mat overlay;
  if (!rgb.empty()) {
    cv::cvtColor(rgb, overlay, cv::COLOR_RGB2BGR);
  } else {
    cv::Mat d8;
    cv::normalize(depth, d8, 0, 255, cv::NORM_MINMAX, CV_8U);
    cv::cvtColor(d8, overlay, cv::COLOR_GRAY2BGR);
  }
  return overlay;
}

// One grasp in grasps.json: its pixels and, with a camera, its command in W as `nasgrasp run`
// plans it (default trial settings), with "rejected" naming why when the finger check rejects it
// (run then tries the next-ranked grasp) or no depth lies under it. With a
// `figure_path`, the grasp-depth figure of its plan is written there.
nlohmann::json GraspJson(const PixelGrasp& g, const CameraConfig* camera, const RgbdFrame& frame,
                         const GripperConfig& gripper, const std::string& figure_path) {
  nlohmann::json j{{"u", g.u}, {"v", g.v}, {"angle_rad", g.angle_rad}, {"opening_px", g.opening_px},
                   {"jaw_px", g.jaw_px}, {"quality", g.quality}};
  if (camera == nullptr) return j;
  const GripperPlanning planning{gripper, {}};
  const PixelGraspConfig config;
  const PixelGraspPlan plan = PlanPixelGrasp(*camera, frame, g, config, planning);
  if (!figure_path.empty() && plan.planned) {
    const cv::Mat figure = DrawGraspDepthFigure(*camera, frame, plan, config, planning);
    WriteAtomically(figure_path, [&](const std::string& tmp) { return cv::imwrite(tmp, figure); });
  }
  if (!plan.planned) {
    j["rejected"] = plan.problem;  // no depth under it
    return j;
  }
  const GraspCommand& w = plan.candidate;
  j["world"] = {{"x", w.p_WT.x()}, {"y", w.p_WT.y()}, {"z", w.p_WT.z()}, {"yaw", w.yaw}, {"width_m", w.width_m}};
  if (!plan.command) j["rejected"] = plan.problem;  // the finger check: run tries the next grasp
  return j;
}

// What a detector found, and what a network saw (empty for the antipodal baseline and commands).
struct Found {
  std::vector<PixelGrasp> grasps;  // in image pixels
  torch::Tensor input;             // [1,C,S,S] float32
  GraspMaps maps;
  std::shared_ptr<GraspNetworkImpl> network;  // this project's network (for the CAM)
  std::string arch;                // what grasps.json calls the detector
  CropBox crop;
  bool network_crop = false;       // draw the crop on the overlay
};

// `network`: the loaded --model file, null for the antipodal baseline.
Found DetectWithModel(const DetectFlags& flags, std::shared_ptr<GraspNetworkImpl> network, const cv::Mat& rgb,
                      const cv::Mat& depth, const CropBox& crop, const std::optional<CameraConfig>& camera,
                      double stroke_m) {
  Found f;
  f.crop = crop;
  if (!network) {
    if (depth.empty()) throw std::invalid_argument("the antipodal detector needs --depth");
    FloatImage d{depth.cols, depth.rows, std::vector<float>(depth.begin<float>(), depth.end<float>())};
    AntipodalConfig config;
    config.top_k = flags.top_k;
    // Without a camera the stroke in pixels is unknown: the config's default.
    f.grasps = camera ? DetectAntipodalGraspsForStroke(d, camera->intrinsics.fx, stroke_m, config)
                      : DetectAntipodalGrasps(d, config);
    f.arch = "antipodal";
    return f;
  }
  f.network = network;
  PostprocessConfig post;
  post.top_k = flags.top_k;
  const CropDetection found = DetectInCrop(*f.network, rgb, depth, crop, PreprocessConfig{}, post);
  f.input = found.input;
  f.maps = found.maps;
  f.grasps = found.grasps;
  f.arch = f.network->spec.Serialize();
  f.network_crop = true;
  return f;
}

// `--detector`: a TorchScript/ONNX file with its conventions, or a command (which crops itself).
Found DetectWithSpec(const DetectFlags& flags, const DetectorSpec& spec, const cv::Mat& rgb, const cv::Mat& depth,
                     const std::optional<CameraConfig>& camera, const RgbdFrame& frame) {
  Found f;
  f.arch = spec.name;
  if (spec.is_map_file()) {
    DetectFlags sized = flags;
    sized.crop = ExportedCropSize(spec, flags.crop);
    f.crop = CropFor(sized, rgb.empty() ? depth : rgb, camera, frame);
    const auto network = LoadExportedNetwork(spec);
    PostprocessConfig post;
    post.top_k = flags.top_k;
    const CropDetection found = DetectWithExportedNetwork(*network, spec.conventions, rgb, depth, f.crop, post);
    f.input = found.input;
    f.maps = found.maps;
    f.grasps = found.grasps;
    f.network_crop = true;
    return f;
  }
  if (!camera || rgb.empty() || depth.empty()) throw std::invalid_argument("a command detector needs --rgb, --depth and --camera");
  CommandDetectorConfig config = CommandConfig(spec, flags.crop);  // runs in the entry file's folder
  config.top_k = flags.top_k;
  CommandDetector detector(config);
  RgbdFrame full = frame;
  full.rgb.assign(rgb.data, rgb.data + rgb.total() * 3);
  const Detection d = detector.Detect(full, *camera, false);
  f.grasps = d.grasps;
  if (static_cast<int>(f.grasps.size()) > flags.top_k) f.grasps.resize(flags.top_k);
  f.crop = d.crop;
  return f;
}

void Run(const DetectFlags& flags) {
  if (flags.model.empty() == flags.detector.empty()) throw std::invalid_argument("give --model or --detector");
  // --detector {model: F} or {baseline: antipodal} is --model F / antipodal. Model files are
  // checked before the images are read.
  std::string model = flags.model;
  std::optional<DetectorSpec> spec;
  if (!flags.detector.empty()) {
    spec = ParseDetectorSpec(flags.detector);
    if (spec->baseline == "hint") throw std::invalid_argument("--detector: `hint` needs a scene; use `nasgrasp run`");
    model = spec->baseline.empty() ? spec->model : spec->baseline;
  }
  std::shared_ptr<GraspNetworkImpl> network;
  if (!model.empty() && model != "antipodal") {
    network = LoadModel(model);
    OverrideDepthScaling(flags.depth_scaling, network.get());
  }
  cv::Mat rgb, depth;  // CV_8UC3 RGB, CV_32FC1 metres
  ReadImages(flags, &rgb, &depth);
  const cv::Mat& any = rgb.empty() ? depth : rgb;
  std::optional<CameraConfig> camera;
  if (!flags.camera.empty()) camera = ReadCameraJson(flags.camera);
  RgbdFrame frame;  // the depth as the trials see it
  if (!depth.empty()) {
    frame.width = depth.cols;
    frame.height = depth.rows;
    frame.depth.assign(depth.begin<float>(), depth.end<float>());
  }
  const GripperConfig gripper;  // the trials' default gripper
  const Found found = model.empty() ? DetectWithSpec(flags, *spec, rgb, depth, camera, frame)
                                    : DetectWithModel(flags, network, rgb, depth, CropFor(flags, any, camera, frame),
                                                      camera, gripper.stroke_m);
  std::filesystem::create_directories(flags.out);
  if (found.input.defined()) WriteNetworkView(flags.out, found.input, found.maps);
  nlohmann::json out;
  out["model"] = flags.detector.empty() ? flags.model : flags.detector;
  out["arch"] = found.arch;
  out["crop"] = {{"u0", found.crop.u0}, {"v0", found.crop.v0}, {"size", found.crop.size}};
  out["grasps"] = nlohmann::json::array();
  cv::Mat overlay = OverlayBase(rgb, depth);
  const CropBox& crop = found.crop;
  if (found.network_crop) cv::rectangle(overlay, cv::Rect(crop.u0, crop.v0, crop.size, crop.size), cv::Scalar(200, 200, 200), 1);
  for (std::size_t i = 0; i < found.grasps.size(); ++i) {
    const PixelGrasp& g = found.grasps[i];
    const bool planned = camera && !depth.empty();
    out["grasps"].push_back(GraspJson(g, planned ? &*camera : nullptr, frame, gripper,
                                      i == 0 ? flags.out + "/grasp_depth.png" : ""));
    DrawGraspRectangle(&overlay, GraspRectangle::FromPixelGrasp(g),
                       i == 0 ? cv::Scalar(0, 0, 255) : cv::Scalar(0, 200, 255));
  }
  WriteAtomically(flags.out + "/overlay.png", [&](const std::string& tmp) { return cv::imwrite(tmp, overlay); });
  if (found.network && !found.network->LayerNames().empty()) {
    WriteCam(flags, *found.network, found.input, crop, any.size(), overlay, &out);
  }
  WriteFileAtomically(flags.out + "/grasps.json", out.dump(2) + "\n");
  if (flags.json) {
    std::cout << out.dump(2) << "\n";
  } else {
    std::cout << found.grasps.size() << " grasps; wrote grasps.json, overlay.png" << (camera ? ", grasp_depth.png" : "")
              << (found.input.defined() ? ", network_view.png" : "") << (out.contains("cam_layer") ? ", cam.png" : "")
              << " to " << flags.out << "\n";
  }
}

}  // namespace

void RegisterDetectCommand(CLI::App* app) {
  auto flags = std::make_shared<DetectFlags>();
  auto* cmd = app->add_subcommand("detect", "Detect grasps in an RGB-D image with a model file or another detector");
  cmd->add_option("--model", flags->model, "Model file, or `antipodal` for the non-learned detector");
  cmd->add_option("--detector", flags->detector,
                  "Instead of --model: a detector entry as in an experiment file, inline YAML or a YAML file, e.g. "
                  "\"{torchscript: g.pt, preset: ggcnn}\", \"{onnx: g.onnx, preset: grconvnet}\", "
                  "\"{command: 'python3 my_detector.py'}\"");
  cmd->add_option("--rgb", flags->rgb, "RGB image (PNG)");
  cmd->add_option("--depth", flags->depth, "Depth image (float32 TIFF, metres)");
  cmd->add_option("--camera", flags->camera, "camera.json (as written by `nasgrasp render`): adds grasps in W");
  cmd->add_option("--out", flags->out, "Output folder")->required();
  cmd->add_option("--center", flags->center,
                  "Crop centre U,V [px], or `object` (what stands out of the table, as the trials crop; needs "
                  "--camera); default: the image centre");
  cmd->add_option("--crop", flags->crop, "Crop side in the image [px], resized to the network input")->capture_default_str();
  cmd->add_option("--top", flags->top_k, "Grasps to keep")->capture_default_str();
  cmd->add_option("--cam-layer", flags->cam_layer, "Layer for the CAM (default: the last RSC block)");
  cmd->add_option("--mask", flags->mask,
                  "Instance mask (mask.png of `nasgrasp render`): reports the CAM's share on the object");
  cmd->add_option("--object-id", flags->object_id, "Mask id of the object (default: every id > 1)");
  cmd->add_option("--depth-scaling", flags->depth_scaling, "Override the model's depth scaling: crop or support");
  cmd->add_flag("--json", flags->json, "Print grasps.json");
  cmd->callback([flags] { Run(*flags); });
}

}  // namespace nasgrasp::app
