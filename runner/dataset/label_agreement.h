#pragma once
// How far the dataset's labels can be trusted: the same candidates, drawn and planned exactly as
// the generator draws and plans them, labelled by the floating gripper (sim/trial/gripper_labeller.h)
// and executed by the full UR5 trial (sim/trial/single_trial.h, the experiments' settings).

#include <optional>
#include <string>
#include <vector>

#include "runner/dataset/dataset_generator.h"

namespace nasgrasp {

/// One candidate's two outcomes.
struct AgreementRow {
  int scene = 0;
  std::string object;
  PixelGrasp grasp;
  GraspCommand command;  ///< what both executed: the TCP's position and yaw in W, the opening
  bool trial_success = false, labeller_success = false;
  std::string trial_reason, labeller_reason;
  std::string trial_detail, labeller_detail;
  double trial_s = 0.0, labeller_s = 0.0;  ///< wall time of each [s]
};

struct AgreementTable {
  std::vector<AgreementRow> rows;  ///< candidates that planned to a command (the others have no label)
  int both_success = 0, both_failure = 0;
  int trial_only = 0;     ///< the trial succeeded, the labeller did not
  int labeller_only = 0;  ///< the labeller succeeded, the trial did not
  int unplanned = 0;      ///< candidates without a command (no depth, finger check): not executed
  /// What the trial is compared with: "labeller", or the trial itself with the object moved.
  std::string second = "labeller";
  double trial_s = 0.0, labeller_s = 0.0;

  int size() const { return static_cast<int>(rows.size()); }
  double agreement() const { return size() ? double(both_success + both_failure) / size() : 0.0; }
  double trial_success_fraction() const { return size() ? double(both_success + trial_only) / size() : 0.0; }
};

/// Scenes 0 .. scenes-1 of `generator` drawn without piles (the trial has one object), `candidates`
/// planned candidates each, both ways, with a progress line on stderr. The procedural objects
/// are written to generator.out_dir/_objects.
/// With trial_shift_m set, the second label is not the labeller's but a second UR5 trial with the
/// object placed trial_shift_m further along X: how repeatable the trial itself is (0: exactly).
/// @throws std::invalid_argument when scenes or candidates is below 1.
AgreementTable MeasureAgreement(const DatasetGeneratorConfig& generator, const TrialConfig& trial, int scenes,
                                int candidates, std::optional<double> trial_shift_m = std::nullopt);

/// The table as JSON: counts, agreement, class balance, attempts/s of both, the disagreements,
/// and every executed candidate (`rows`) with both outcomes and details.
std::string AgreementJson(const AgreementTable& table);
/// The table for people: the 2 x 2 counts, agreement and the disagreements by reason.
std::string AgreementText(const AgreementTable& table);

}  // namespace nasgrasp
