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
#include "model/cam.h"
#include "model/grasp_drawing.h"
#include "model/model_file.h"
#include "model/preprocess.h"
#include "runner/detector.h"
#include "runner/grasp_depth_figure.h"
#include "runner/pixel_grasp_command.h"
#include "sim/camera.h"
#include "sim/render_output.h"

namespace nasgrasp::app {
namespace {

struct DetectFlags {
  std::string model, rgb, depth, camera, out, center, cam_layer, mask, depth_scaling;
  int object_id = -1;
  int crop = 224;
  int top_k = 5;
  bool json = false;
};

// What the network saw and said: its depth input (first channel, grey, [0, 1]) and its quality
// map (JET, 0..1), both at the network's input size, beside each other in network_view.png.
void WriteNetworkView(const std::string& out_dir, const torch::Tensor& input, const GraspMaps& maps) {
  auto to8 = [](const torch::Tensor& t) {
    const auto c = t.squeeze().clamp(0.0, 1.0).mul(255.0).to(torch::kUInt8).contiguous();
    return cv::Mat(static_cast<int>(c.size(0)), static_cast<int>(c.size(1)), CV_8UC1, c.data_ptr<std::uint8_t>()).clone();
  };
  cv::Mat first = to8(input.select(1, 0)), quality = to8(maps.quality), first_bgr, quality_bgr, view;
  if (input.size(1) == 3) first = to8(input.select(1, 0) + 0.5);  // RGB only: the red channel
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
  const PixelGraspPlan plan = PlanPixelGrasp(*camera, frame, g, PixelGraspConfig{}, planning);
  if (!figure_path.empty() && plan.planned) {
    const cv::Mat figure = DrawGraspDepthFigure(*camera, frame, plan, planning);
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

void Run(const DetectFlags& flags) {
  const bool antipodal = flags.model == "antipodal";
  std::shared_ptr<GraspNetworkImpl> network;
  ArchSpec spec;
  if (antipodal) {
    spec.arch = "antipodal";
    spec.input = "depth";
  } else {
    network = LoadModel(flags.model);
    OverrideDepthScaling(flags.depth_scaling, network.get());
    spec = network->spec;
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
  const CropBox crop = CropFor(flags, any, camera, frame);
  PreprocessConfig pre;
  std::vector<PixelGrasp> grasps;  // in image pixels
  const GripperConfig gripper;     // the trials' default gripper
  torch::Tensor input;
  if (antipodal) {
    if (depth.empty()) throw std::invalid_argument("the antipodal detector needs --depth");
    FloatImage d{depth.cols, depth.rows, std::vector<float>(depth.begin<float>(), depth.end<float>())};
    AntipodalConfig config;
    config.top_k = flags.top_k;
    // Without a camera the stroke in pixels is unknown: the config's default.
    grasps = camera ? DetectAntipodalGraspsForStroke(d, camera->intrinsics.fx, gripper.stroke_m, config)
                    : DetectAntipodalGrasps(d, config);
  } else {
    PostprocessConfig post;
    post.top_k = flags.top_k;
    const CropDetection found = DetectInCrop(*network, rgb, depth, crop, pre, post);
    input = found.input;
    WriteNetworkView(flags.out, input, found.maps);
    grasps = found.grasps;
  }

  std::filesystem::create_directories(flags.out);
  nlohmann::json out;
  out["model"] = flags.model;
  out["arch"] = spec.Serialize();
  out["crop"] = {{"u0", crop.u0}, {"v0", crop.v0}, {"size", crop.size}};
  out["grasps"] = nlohmann::json::array();
  cv::Mat overlay = OverlayBase(rgb, depth);
  if (!antipodal) cv::rectangle(overlay, cv::Rect(crop.u0, crop.v0, crop.size, crop.size), cv::Scalar(200, 200, 200), 1);
  for (std::size_t i = 0; i < grasps.size(); ++i) {
    const PixelGrasp& g = grasps[i];
    const bool planned = camera && !depth.empty();
    const nlohmann::json j = GraspJson(g, planned ? &*camera : nullptr, frame, gripper,
                                       i == 0 ? flags.out + "/grasp_depth.png" : "");
    out["grasps"].push_back(j);
    DrawGraspRectangle(&overlay, GraspRectangle::FromPixelGrasp(g),
                       i == 0 ? cv::Scalar(0, 0, 255) : cv::Scalar(0, 200, 255));
  }
  WriteAtomically(flags.out + "/overlay.png", [&](const std::string& tmp) { return cv::imwrite(tmp, overlay); });
  if (network && !network->LayerNames().empty()) WriteCam(flags, *network, input, crop, any.size(), overlay, &out);
  WriteFileAtomically(flags.out + "/grasps.json", out.dump(2) + "\n");
  if (flags.json) {
    std::cout << out.dump(2) << "\n";
  } else {
    std::cout << grasps.size() << " grasps; wrote grasps.json, overlay.png" << (camera ? ", grasp_depth.png" : "")
              << (antipodal ? "" : ", network_view.png") << (out.contains("cam_layer") ? ", cam.png" : "") << " to " << flags.out << "\n";
  }
}

}  // namespace

void RegisterDetectCommand(CLI::App* app) {
  auto flags = std::make_shared<DetectFlags>();
  auto* cmd = app->add_subcommand("detect", "Detect grasps in an RGB-D image with a model file");
  cmd->add_option("--model", flags->model, "Model file, or `antipodal` for the non-learned detector")
      ->required();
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
