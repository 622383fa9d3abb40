#pragma once

// The protocol library as the GUI sees it (clinical.md "Exercise protocols"): the shipped templates
// and the clinic's versioned protocols, and the validation of one version for one patient before it
// can run. The app implements it over the protocol repository (as the signed-in user) and the robot
// description the application runs with.

#include "core/clinical/protocol_version.hpp"

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace genu::ui {

// One instant of the planned path, for the preview (SI: s, m, rad).
struct PlannedPoint {
    double t = 0.0;
    double x = 0.0;     // platform centre, m
    double z = 0.0;     // m
    double theta = 0.0; // rad, about the fixed y axis (ankle)
    double psi = 0.0;   // rad, about the platform normal (tibial rotation)
    int stage = 0;
};

// What validation found for one protocol version and one patient.
struct ProtocolCheck {
    bool ok = false;
    // Why it cannot run (empty when ok): the first path violation (stroke, cone, singularity
    // margin, speed, force) with where it happens, or a parameter the planner refused.
    std::vector<std::string> reasons;
    double legMassKg = 0.0;    // the expected leg mass the forces were checked with
    std::string legMassSource; // how it was found, e.g. "4.3 kg, 6.1 % of the body mass (70.0 kg)"
    std::string estimator;     // wls or rls: what a session of this version will run
    std::string estimatorReason; // e.g. "passive exercise: window least squares"
    double durationS = 0.0;
    int repetitions = 0;
    std::vector<PlannedPoint>
        path; // the planned reference, sampled for the preview (empty if unplannable)
};

class ProtocolService {
public:
    virtual ~ProtocolService() = default;

    // The newest version of every protocol (templates and the clinic's), by name.
    virtual std::vector<clinical::ProtocolVersion> list() = 0;
    // Every version of one protocol, oldest first.
    virtual std::vector<clinical::ProtocolVersion> versions(const std::string& name) = 0;
    virtual clinical::ProtocolVersion version(std::int64_t versionId) = 0;
    // Saves a clinic protocol: version 1 under a new name, or the next version of a clinic
    // protocol. A template's name is refused (ServiceError on "name"): save a copy under a new
    // name. Returns the saved version (id, version number, creation time).
    virtual clinical::ProtocolVersion save(const clinical::ProtocolVersion& protocol) = 0;
    // Validates PROTOCOL (saved or not) against the robot and, when given, the patient's expected
    // leg mass (without a patient: the empty platform). Throws ServiceError only when the check
    // itself cannot be made (unknown patient, permission); a rejected protocol is ok = false.
    virtual ProtocolCheck check(
        const clinical::ProtocolVersion& protocol, std::optional<std::int64_t> patientId) = 0;
    // Whether the signed-in user may save protocols.
    virtual bool mayEdit() const = 0;
};

} // namespace genu::ui
