#pragma once

// From a stored protocol version (exercise, mode, estimator and the parameters JSON object that the
// templates in resources/protocols/ and the clinic's protocols carry) to what a session runs: the
// core parameters of protocols.hpp, the planned Trajectory, and the estimator with its settings
// (clinical.md "Exercise protocols", "Running a session"; algorithms.md for the estimators).
//
// The parameters object (SI units, angles in rad):
//   linear_speed_m_s, angular_speed_rad_s                  peak speeds of every move (required)
//   max_linear_speed_without_confirmation_m_s,
//   max_angular_speed_without_confirmation_rad_s           the clinic's thresholds (default and at
//                                                          most the clinical 20 mm/s, 2 deg/s)
//   high_speed_confirmed                                   the therapist confirmed faster speeds
//   repetitions (required), warm_up_repetitions, warm_up_amplitude (fraction)
//   centre_pose {x_m, z_m, theta_rad, psi_rad}             where the exercise starts and rests
//   (required) estimator_parameters {wls {S, et, ct, nt, qpt}, rls {lambda, vt, v, sigma0}} (paper
//   defaults)
// per exercise:
//   flexion-extension, flexion-extension-rotations: amplitude {x_m, z_m, theta_rad, psi_rad}: half
//     the x travel, the rise of the ends above the start, theta and psi at the ends (rotations: the
//     angles required); hold_at_ends_s. centre_pose is the bottom of the ellipse.
//   tibial-rotation: amplitude {psi_rad} (internal and external), hold_at_ends_s.
//   ankle-rotation: amplitude {theta_rad} (dorsal and plantar), hold_at_ends_s.
//   lachman: knee_flexion_rad (20-30 deg), translation_m, translation_range_m [low, high] (within
//     3-10 mm), hold_s; linear_speed_m_s is the translation speed (2-5 mm/s); knee_arc_length_m.
//   pivot-shift: internal_rotation_psi_rad (psi, 0 to -20 deg), anterior_offset_m (3-5 mm),
//     knee_flexion_start_rad, knee_flexion_end_rad, knee_arc_length_m, hold_s.
// For the clinical tests the knee arc (robot-model.md) is placed so that it passes through
// centre_pose at the test's starting flexion: centre_pose is where the test starts.
// Members not listed are ignored (a protocol may carry notes for the clinician).

#include "core/clinical/protocol_version.hpp"
#include "core/trajectory/motion_profile.hpp"
#include "core/trajectory/protocols.hpp"

#include <cstdint>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <variant>

namespace genu::trajectory {

// A protocol version that cannot be planned. path names the offending member by its JSON pointer,
// e.g. "/parameters/amplitude/x_m" (core/json/json_reader.hpp words the type errors); "exercise",
// "mode", "estimator" and "parameters" name the version's own fields as a whole.
class ProtocolPlanError : public std::invalid_argument {
public:
    ProtocolPlanError(std::string path, const std::string& problem);
    const std::string& path() const noexcept { return path_; }

private:
    std::string path_;
};

enum class PlannedEstimator : std::uint8_t { WindowLeastSquares, RecursiveLeastSquares };
// "wls", "rls".
const char* plannedEstimatorName(PlannedEstimator estimator) noexcept;

// Algorithm 1's settings (window_least_squares.hpp); defaults are the paper's.
struct WindowLeastSquaresSettings {
    int windowSize = 400;                // S (samples)
    double errorThreshold = 0.001;       // et (m)
    double convergenceThreshold = 0.001; // ct
    double conditionThreshold = 400.0;   // nt
    double velocityThreshold = 0.001;    // qpt (m/s)
};

// Algorithm 2's settings (recursive_least_squares.hpp); defaults are the paper's.
struct RecursiveLeastSquaresSettings {
    double forgettingFactor = 0.999;  // lambda_f
    double varianceThreshold = 0.001; // vt
    double noiseVariance = 0.01;      // V = v I_4 (N^2)
    double initialVariance = 1e-5;    // Sigma0 = sigma0 I_EP
};

struct EstimatorPlan {
    PlannedEstimator kind = PlannedEstimator::WindowLeastSquares;
    std::string requested; // what was asked: auto, wls or rls
    std::string reason;    // why this one, e.g. "passive exercise: window least squares"
    WindowLeastSquaresSettings wls;
    RecursiveLeastSquaresSettings rls;
};

using ProtocolParameters = std::variant<FlexionExtensionParameters, KneeRotationParameters,
    AnkleRotationParameters, LachmanParameters, PivotShiftParameters>;

// A guided active exercise (path_guidance.hpp): parameters "guidance_percent" (0..100, the
// guidance it starts at; the therapist changes it during the session) and, optionally,
// "corridor_half_width_m" (3..20 mm) and "isokinetic_speed_m_s" (5..50 mm/s of the platform's
// centre: an isokinetic exercise, the reference never faster) and "resistance_n" (1..50 N along
// the path: a resisted exercise).
struct GuidancePlan {
    double guidance = 1.0;            // 0..1
    double corridorHalfWidth = 0.010; // m
    double isokineticSpeed = 0.0;     // m/s, 0: not isokinetic
    double resistanceN = 0.0;         // N along the path, 0: not resisted
};

struct ProtocolPlan;
// Why this plan cannot be guided (not an active exercise, or a clinical test), or nullptr when it
// can: the one rule for the protocol's guidance_percent and the operator's --guidance.
const char* whyNotGuided(const ProtocolPlan& plan) noexcept;

struct ProtocolPlan {
    ProtocolType type = ProtocolType::FlexionExtension;
    ExerciseMode mode = ExerciseMode::Passive;
    ProtocolParameters parameters;
    Trajectory trajectory;
    EstimatorPlan estimator;
    std::optional<GuidancePlan> guidance; // empty: the path tracked in position (100 %)
};

// The exercise names of the stored versions: flexion-extension, flexion-extension-rotations,
// tibial-rotation, ankle-rotation, lachman, pivot-shift. Throws ProtocolPlanError at "exercise".
ProtocolType protocolTypeFromExercise(std::string_view exercise);
const char* exerciseName(ProtocolType type) noexcept;

// estimatorOverride: empty to use the version's estimator, else auto, wls or rls (the operator's
// choice, e.g. genu-cli session run --estimator). Throws ProtocolPlanError.
ProtocolPlan planProtocol(
    const clinical::ProtocolVersion& version, std::string_view estimatorOverride = {});
ProtocolPlan planProtocol(std::string_view exercise, std::string_view mode,
    std::string_view estimator, std::string_view parametersJson,
    std::string_view estimatorOverride = {});

} // namespace genu::trajectory
