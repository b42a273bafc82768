#pragma once
// Internal to the sensor module: the Embree devices every ray caster of the module shares.
#include <string>

#include <embree3/rtcore.h>

namespace pilepick::sensor_detail {

/// One Embree device per configuration for the process: creating one costs milliseconds.
/// Throws std::runtime_error when Embree refuses the configuration.
RTCDevice embreeDevice(const std::string& config = {});

}  // namespace pilepick::sensor_detail
