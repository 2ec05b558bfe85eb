// A tiny search on a synthetic dataset: it writes the log, the effectiveness table, the pruned
// space and the plot; two workers give the same log as one; a search killed half-way and resumed
// ends with exactly the candidates of an uninterrupted one.

#include <gtest/gtest.h>

#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <thread>

#include "model/architecture_search.h"
#include "model/grasp_dataset.h"
#include "model/grasp_network.h"
#include "model/model_file.h"

namespace nasgrasp {
namespace {

namespace fs = std::filesystem;

fs::path TinyDataset() {
  const fs::path dir = fs::temp_directory_path() / "nasgrasp_search_ds";
  fs::remove_all(dir);
  for (int i = 0; i < 8; ++i) {
    const std::string object = "bar" + std::to_string(i % 4), stem = std::to_string(i) + "_" + object;
    fs::create_directories(dir / object);
    cv::Mat rgb(128, 128, CV_8UC3, cv::Scalar(150, 150, 150));
    cv::Mat depth(128, 128, CV_32FC1, cv::Scalar(0.70f));
    const GraspRectangle bar{64, 64, 0.4 * i + M_PI / 2, 50, 14};
    std::vector<cv::Point> poly;
    for (const auto& p : bar.Corners()) poly.emplace_back(static_cast<int>(p.u), static_cast<int>(p.v));
    cv::fillConvexPoly(rgb, poly, cv::Scalar(40, 40, 200));
    cv::fillConvexPoly(depth, poly, cv::Scalar(0.67f));
    cv::imwrite((dir / object / (stem + "_RGB.png")).string(), rgb);
    cv::imwrite((dir / object / (stem + "_perfect_depth.tiff")).string(), depth);
    WriteJacquardGrasps((dir / object / (stem + "_grasps.txt")).string(), {{64, 64, 0.4 * i, 28, 10}});
  }
  return dir;
}

SearchConfig Tiny(const fs::path& data, const std::string& out, int workers) {
  SearchConfig c;
  c.data = {"jacquard:" + data.string()};
  c.split = {"image", 4, 0, 0};
  c.iterations = 6;
  c.second_iterations = 2;
  c.proxy_fraction = 1.0;
  c.proxy_epochs = 1;
  c.proxy_size = 64;  // the proxy's smaller input: the finalists retrain at 224
  c.batch = 4;
  c.top_k = 4;
  c.final_top = 1;
  c.final_epochs = 1;
  c.workers = workers;
  c.out_dir = (fs::temp_directory_path() / out).string();
  c.progress = false;
  fs::remove_all(c.out_dir);
  return c;
}

std::vector<std::string> GenomesAndScores(const SearchResult& r) {
  std::vector<std::string> out;
  for (const auto& c : r.candidates) {
    out.push_back(c.genome + " " + std::to_string(c.accuracy) + " " + std::to_string(c.iou));
  }
  return out;
}

TEST(ArchitectureSearchTest, WritesTablesAndIsIndependentOfWorkersAndKills) {
  const fs::path data = TinyDataset();
  SearchConfig one = Tiny(data, "nasgrasp_search_one", 1);
  const SearchResult a = RunSearch(one);
  ASSERT_EQ(a.candidates.size(), 8u);
  for (const char* file : {"search_log.jsonl", "effectiveness.md", "effectiveness.csv", "pruned_space.json",
                           "final.md", "accuracy_vs_params.png"}) {
    EXPECT_TRUE(fs::exists(fs::path(one.out_dir) / file)) << file;
  }
  // The best structure and model II (the reference, stage 0), both retrained.
  ASSERT_EQ(a.final.size(), 2u);
  const auto searched = std::find_if(a.final.begin(), a.final.end(), [](const Candidate& c) { return c.stage != 0; });
  const auto reference = std::find_if(a.final.begin(), a.final.end(), [](const Candidate& c) { return c.stage == 0; });
  ASSERT_NE(searched, a.final.end());
  ASSERT_NE(reference, a.final.end());
  EXPECT_EQ(reference->genome, kModelTwo);
  EXPECT_GT(reference->params, 0);
  std::string run = searched->genome;
  std::replace(run.begin(), run.end(), ',', '_');
  EXPECT_TRUE(fs::exists(fs::path(one.out_dir) / "final" / run / "final_result.json"));
  EXPECT_TRUE(fs::exists(fs::path(one.out_dir) / "final" / run / "model.pt"));
  EXPECT_EQ(LoadModel((fs::path(one.out_dir) / "final" / run / "model.pt").string())->spec.input_size, 224);
  EXPECT_EQ(a.pruned.normal.size(), 4u);
  EXPECT_EQ(a.pruned.attention.size(), 3u);
  EXPECT_EQ(a.pruned.reduction.size(), 4u);
  for (const auto& c : a.candidates) {
    if (c.stage != 2) continue;
    const auto cells = ParseGenome(c.genome);
    EXPECT_NE(std::find(a.pruned.attention.begin(), a.pruned.attention.end(), cells[2]), a.pruned.attention.end());
  }
  const SearchResult b = RunSearch(Tiny(data, "nasgrasp_search_two", 2));
  EXPECT_EQ(GenomesAndScores(a), GenomesAndScores(b));

  // Killed once two candidates are logged, then resumed.
  SearchConfig killed = Tiny(data, "nasgrasp_search_killed", 2);
  const pid_t pid = fork();
  if (pid == 0) {
    setpgid(0, 0);
    RunSearch(killed);
    _exit(0);
  }
  const fs::path parts = fs::path(killed.out_dir) / "parts";
  auto lines = [&] {
    int n = 0;
    if (fs::is_directory(parts)) {
      for (const auto& e : fs::directory_iterator(parts)) {
        std::ifstream f(e.path());
        std::string l;
        while (std::getline(f, l)) ++n;
      }
    }
    return n;
  };
  for (int k = 0; k < 1200 && lines() < 2; ++k) std::this_thread::sleep_for(std::chrono::milliseconds(50));
  kill(-pid, SIGKILL);
  waitpid(pid, nullptr, 0);
  EXPECT_THROW(RunSearch(killed), std::runtime_error);  // without --resume
  killed.resume = true;
  EXPECT_EQ(GenomesAndScores(RunSearch(killed)), GenomesAndScores(a));
}

}  // namespace
}  // namespace nasgrasp
