#pragma once

#include "core/model/robot_description.hpp"

#include <stdexcept>
#include <string>
#include <string_view>

namespace genu::model {

// A robot description file that cannot be used. keyPath is the JSON pointer (RFC 6901) of the
// offending key ("/bodies/42/mass_kg"; "" for the whole document), problem says what is wrong;
// what() is "<keyPath>: <problem>" (only the problem for the whole document). line and column
// (1-based) locate the syntax error, or the value refused; 0 for a problem of the whole description
// found after reading it (e.g. a relevant parameter defined twice).
class DescriptionError : public std::runtime_error {
public:
    DescriptionError(std::string keyPath, std::string problem, int line = 0, int column = 0);
    const std::string& keyPath() const noexcept { return keyPath_; }
    const std::string& problem() const noexcept { return problem_; }
    int line() const noexcept { return line_; }
    int column() const noexcept { return column_; }

private:
    std::string keyPath_;
    std::string problem_;
    int line_;
    int column_;
};

// Reads a robot description (format "genu-robot-description", format_version 1; the built-in CF1
// file resources/robots/upv-3ups-rpu-cf1.json is the reference example). Top-level keys:
//   format, format_version, name, configuration, source (strings except format_version = 1)
//   geometry: base_radius_m[3], central_offset_m, beta2_deg, beta3_deg, platform_radius_m[3],
//             alpha2_deg, alpha3_deg (the lab's parameter vector; radii > 0)
//   bodies: "11", "12", "21", "22", "31", "32", "41", "42", "m", each
//           {mass_kg >= 0, com_m[3], inertia_kg_m2[6] = Ixx Ixy Ixz Iyy Iyz Izz about the COM}
//           with the inertia symmetric positive semi-definite and its principal moments obeying
//           the triangle inequality (both to 1e-4 of the trace: published data are rounded)
//   limits: strokes_m[4][2] (0 < min < max), spherical_cone_deg and central_u_joint_deg in (0,
//   180],
//           determinant_min > 0, ots_angle_min_deg in (0, 90), speed_max_m_s[4] > 0
//   drives[4]: force_per_volt_n, saturation_v, metres_per_count > 0; reflected_inertia_kg,
//           current_loop_time_constant_s >= 0; dac_bits integer in [1, 32]
//   friction[4]: coulomb_n, viscous_n_s_per_m >= 0; smoothing_velocity_m_s > 0
//   gains: paper and lab, each {kp_n_per_m[4], kd_n_s_per_m[4]} >= 0
//   home_pose[4]: x_m, z_m (m), theta, psi (rad)
//   proposed: {JSON pointer: note} for values that are not public; each pointer must name an
//           existing key; a "*" segment stands for every element of an array or member of an object
//   relevant_parameters (optional): [{name, leading, terms: [{parameter, coefficient}], value?}]
//           with parameter names of gravityParameterNames(); leading must be one of the terms.
// Every key is required unless marked optional, unknown keys are errors, numbers must be finite.
// Angles are degrees in the file and radians in RobotDescription; geometry is derived.
// Throws DescriptionError.
RobotDescription parseRobotDescription(std::string_view jsonText);

// The built-in description (configuration CF1, builtinRobotDescriptionJson()).
RobotDescription defaultRobotDescription();

// The description as an indented file that parseRobotDescription() reads back to an equal value:
// parseRobotDescription(robotDescriptionToJson(d)) == d for every d it returned (and for any d
// whose angles were made as degrees * pi/180; other radians may come back 1 ulp apart).
std::string robotDescriptionToJson(const RobotDescription& description);

} // namespace genu::model
