#pragma once

#include <cstdint>
#include <string>

namespace genu::clinical {

enum class ProtocolOrigin { Template, Clinic };

// One immutable version of an exercise protocol (clinical.md "Exercise protocols"). parameters is
// a JSON object (amplitudes, centre pose, speeds, repetitions, holds, warm-up, estimator settings).
struct ProtocolVersion {
    std::int64_t id = 0; // protocol_versions.id: what a session records
    std::string name;
    int version = 0;
    ProtocolOrigin origin = ProtocolOrigin::Clinic;
    std::string exercise;   // flexion-extension, flexion-extension-rotations, tibial-rotation,
                            // ankle-rotation, lachman, pivot-shift
    std::string mode;       // passive or active
    std::string estimator;  // auto, wls or rls
    std::string parameters; // JSON object text
    std::string createdAt;
};

} // namespace genu::clinical
