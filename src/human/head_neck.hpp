#pragma once
// The head-neck model of the paper, built from the data tables in data/human/head_neck (geometry:
// Mortensen 2018 posed in the VIVA+ 50M seated posture; mechanics: Mattucci & Cronin 2015
// ligaments, Panjabi 2001 segments, VIVA+ muscles): head, C1..C7 and a thorax body carrying T1,
// T6 and the sternum; 6-DOF bushings at C0-C1 ... C7-T1 (lumped discs); ligaments at every level;
// compression-only facets; the 161 Hill muscles of the paper's 19 groups. See docs/model/.
#include <cstddef>
#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "io/toml_reader.hpp"
#include "model/spec.hpp"

namespace necksim::human {

/// Closed-loop control of the head posture (control = "head_posture"; docs/model/biofidelity.md).
/// Defaults: the neck angular-position-feedback controller of the SAFER HBM active-muscle decks
/// (docs/forces/controller.md: KP 1.301 1/rad, KI 0, KD 0.47 s/rad, 20 ms delay, derivative filter
/// 5 ms; activation dynamics T_nc 35 ms, T_a 10 ms, T_d 40 ms).
struct HeadControlOptions {
  bool on = false;
  std::string reference = "global";  // "global" (head in space) or "thorax" (head on the trunk)
  double KP = 1.301, KI = 0.0, KD = 0.47;           // 1/rad, 1/(rad s), s/rad
  double delay = 0.020, derivative_filter = 0.005;  // s
  double T_nc = 0.035, T_a = 0.010, T_d = 0.040;    // s
};

struct HeadNeckOptions {
  std::filesystem::path data_dir;           // data/human/head_neck
  SourceLoc loc;                            // the [head_neck] table
  std::string discs = "lumped";             // "lumped" (6-DOF bushings) or "fe" (hexahedral discs)
  std::string joint_curves = "calibrated";  // rotational disc curves: calibrated | disc_only | none
  // muscles
  bool muscles = true;
  std::string muscle_model =
      "spring_dashpot";  // the paper's revised model; "solid": its base model (passive solids)
  std::string activation = "cadaver";  // a preset of forces/laws/hill.hpp
  std::optional<double> activation_level;
  std::map<std::string, double> group_activation;  // Table 1 group name -> N_a
  bool postural = false;  // add the smallest activations that hold the posture under gravity
  bool postural_balance =
      false;  // ("balance") or change the preset levels up or down by the least amount
  bool postural_tone = false;   // and hold what they cannot by constant moment pairs at the joints
  bool force_velocity = false;  // the paper's simulations: F_v == 1
  double muscle_damping = 0.0;  // C_damp (N s/m); the paper's simulations: 0
  // normalised fibre damping beta [-]: adds C_damp = beta F_max / v_max to each muscle (OpenSim's
  // Millard 2012 fibre damping and its default 0.1: force beta F_max at the velocity v_max)
  double muscle_fiber_damping = 0.1;
  bool passive_muscles = true;
  // "curved": muscles that cross two or more joints without via points follow the vertebrae
  // (a via point on each vertebra they cross); "straight": origin to insertion
  // (docs/model/biofidelity.md)
  std::string muscle_paths = "curved";
  HeadControlOptions control;
  // posture and calibration
  double head_extension_deg = 0.0;  // re-poses the head about C0-C1 before building
  double ligament_scale = 1.0;      // multiplies every ligament force (calibration, documented)
  std::string ligament_slack =
      "neutral_zone";  // "neutral_zone": loose over Panjabi 2001 zones; "none"
  bool ligament_failure = true;
  std::string ligament_rate = "vivaplus";  // strain-rate factor of the VIVA+ curves, or "none"
  bool facets = true;
  bool chin_chest_contact =
      true;  // the chin's soft tissue against the upper chest (frontal flexion)
  std::vector<std::string> levels;  // build only these motion segments (segment tests); empty: all
  bool channels = true;             // the standard output channels (README)
  double joint_damping_ratio =
      1.0;  // of critical for each joint's local mode (docs/model/mechanics.md)
  // "constant": the coefficient of the 1 N m secant everywhere; "tangent": the rotations keep that
  // ratio at the curve's tangent stiffness wherever it is stiffer (the end range)
  std::string joint_damping = "constant";
};

/// Reads the [head_neck] table of a scenario.
HeadNeckOptions readHeadNeckOptions(io::TableReader& r);

/// Adds the model's bodies, sites, elements and channels to `spec`.
void buildHeadNeck(const HeadNeckOptions& opt, Spec& spec);

/// Registers the [head_neck] builder with the scenario reader.
void registerHeadNeckBuilder();

/// The 19 muscle groups of the paper's Table 1, in its order.
const std::vector<std::string>& muscleGroups();

/// How many builds so far took their postural activation (the static optimisation of a human
/// activation state) from the process's cache of exact earlier solutions instead of solving again:
/// the cases of a study share it (src/human/head_neck/activation.cpp).
std::size_t posturalSolutionsReused();

}  // namespace necksim::human
