#include "runner/dataset/label_agreement.h"

#include <chrono>
#include <cstdio>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>
#include <stdexcept>

#include "common/progress_line.h"
#include "common/text_format.h"
#include "common/worker_processes.h"

namespace nasgrasp {
namespace {

double SecondsSince(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

void Tally(const AgreementRow& row, AgreementTable* table) {
  if (row.trial_success && row.labeller_success) ++table->both_success;
  if (!row.trial_success && !row.labeller_success) ++table->both_failure;
  if (row.trial_success && !row.labeller_success) ++table->trial_only;
  if (!row.trial_success && row.labeller_success) ++table->labeller_only;
  table->trial_s += row.trial_s;
  table->labeller_s += row.labeller_s;
  table->rows.push_back(row);
}

}  // namespace

AgreementTable MeasureAgreement(const DatasetGeneratorConfig& generator, const TrialConfig& trial, int scenes,
                                int candidates, std::optional<double> trial_shift_m) {
  if (scenes < 1) throw std::invalid_argument("--scenes must be >= 1");
  if (candidates < 1) throw std::invalid_argument("--candidates must be >= 1");
  DatasetGeneratorConfig config = generator;
  config.candidates.planned = candidates;
  config.draw.pile_fraction = 0.0;  // the UR5 trial has one object
  RendererCache renderers;
  AgreementTable table;
  if (trial_shift_m) table.second = "trial moved " + FormatFixed(1000.0 * *trial_shift_m, 2) + " mm";
  const auto t0 = std::chrono::steady_clock::now();
  ProgressLine line(scenes);
  for (int index = 0; index < scenes; ++index) {
    const PreparedScene scene = PrepareScene(config, index, &renderers);
    if (scene.problem) continue;
    const LabelledObject object = ResolveSceneObjects(scene.scene, config.out_dir).front();
    ObjectPlacement shifted = object.placement;
    shifted.x += trial_shift_m.value_or(0.0);
    for (const DenseCandidate& c : scene.candidates) {
      if (!c.plan.command) {
        ++table.unplanned;
        continue;
      }
      AgreementRow row;
      row.scene = index;
      row.object = scene.scene.folder;
      row.grasp = c.grasp;
      row.command = *c.plan.command;
      auto start = std::chrono::steady_clock::now();
      TrialResult labelled;
      if (trial_shift_m) {
        TrialScene moved = SetUpTrialScene(trial, object.spec, shifted);
        labelled = GraspInScene(trial, &moved, *c.plan.command);
      } else {
        labelled = scene.labeller->Label(*c.plan.command, c.target);
      }
      row.labeller_s = SecondsSince(start);
      start = std::chrono::steady_clock::now();
      TrialScene full = SetUpTrialScene(trial, object.spec, object.placement);
      const TrialResult executed = GraspInScene(trial, &full, *c.plan.command);
      row.trial_s = SecondsSince(start);
      row.trial_success = executed.grasp.success;
      row.labeller_success = labelled.grasp.success;
      row.trial_reason = ReasonName(executed.grasp.reason);
      row.labeller_reason = ReasonName(labelled.grasp.reason);
      row.trial_detail = executed.grasp.detail;
      row.labeller_detail = labelled.grasp.detail;
      Tally(row, &table);
    }
    const double elapsed = SecondsSince(t0);
    const double rate = (index + 1) / elapsed;
    line.Update(index + 1, "scenes " + std::to_string(index + 1) + "/" + std::to_string(scenes) + "  candidates " +
                               std::to_string(table.size()) + "  agreement " + FormatFixed(table.agreement()) + "  " +
                               FormatFixed(rate, 2) + " scenes/s  left " + FormatDuration((scenes - index - 1) / rate));
  }
  line.Finish();
  return table;
}

std::string AgreementJson(const AgreementTable& table) {
  nlohmann::json rows = nlohmann::json::array(), disagreements = nlohmann::json::array();
  for (const auto& row : table.rows) {
    const nlohmann::json j{{"scene", row.scene}, {"object", row.object},
                           {"grasp", {row.grasp.u, row.grasp.v, row.grasp.angle_rad, row.grasp.opening_px}},
                           {"tcp_m", {row.command.p_WT.x(), row.command.p_WT.y(), row.command.p_WT.z()}},
                           {"trial", row.trial_reason}, {"labeller", row.labeller_reason},
                           {"trial_detail", row.trial_detail}, {"labeller_detail", row.labeller_detail}};
    rows.push_back(j);
    if (row.trial_success != row.labeller_success) disagreements.push_back(j);
  }
  const nlohmann::json j{
      {"second", table.second},
      {"candidates", table.size()},
      {"unplanned", table.unplanned},
      {"table", {{"both_success", table.both_success}, {"both_failure", table.both_failure},
                 {"trial_only_success", table.trial_only}, {"labeller_only_success", table.labeller_only}}},
      {"agreement", table.agreement()},
      {"trial_success_fraction", table.trial_success_fraction()},
      {"trial_attempts_per_s", table.trial_s > 0 ? table.size() / table.trial_s : 0.0},
      {"labeller_attempts_per_s", table.labeller_s > 0 ? table.size() / table.labeller_s : 0.0},
      {"disagreements", disagreements},
      {"rows", rows}};
  return j.dump(2) + "\n";
}

std::string AgreementText(const AgreementTable& table) {
  std::ostringstream out;
  out << table.size() << " candidates executed both ways (" << table.unplanned << " had no command)\n\n"
      << "|                    | " << table.second << " success | " << table.second << " failure |\n"
      << "|--------------------|-----------------:|-----------------:|\n"
      << "| UR5 trial success  | " << table.both_success << " | " << table.trial_only << " |\n"
      << "| UR5 trial failure  | " << table.labeller_only << " | " << table.both_failure << " |\n\n"
      << "agreement " << FormatFixed(table.agreement(), 3) << "; the trial succeeded on "
      << FormatFixed(100.0 * table.trial_success_fraction(), 1) << " % of the candidates\n"
      << "attempts/s: UR5 trial " << FormatFixed(table.size() / std::max(table.trial_s, 1e-9), 1) << ", " << table.second << " "
      << FormatFixed(table.size() / std::max(table.labeller_s, 1e-9), 1) << " (one core)\n";
  std::map<std::string, int> kinds;
  for (const auto& row : table.rows) {
    if (row.trial_success != row.labeller_success) ++kinds["trial " + row.trial_reason + ", " + table.second + " " + row.labeller_reason];
  }
  if (!kinds.empty()) out << "\ndisagreements by outcome:\n";
  for (const auto& [kind, n] : kinds) out << "  " << n << "  " << kind << "\n";
  return out.str();
}

}  // namespace nasgrasp
