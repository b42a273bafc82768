#include "embree_device.h"

#include <map>
#include <mutex>
#include <stdexcept>

namespace pilepick::sensor_detail {

RTCDevice embreeDevice(const std::string& config) {
  static std::mutex mutex;
  static std::map<std::string, RTCDevice> devices;
  const std::lock_guard<std::mutex> lock(mutex);
  RTCDevice& dev = devices[config];
  if (!dev) {
    dev = rtcNewDevice(config.empty() ? nullptr : config.c_str());
    if (!dev) throw std::runtime_error("Embree: cannot create a device with config '" + config + "'");
  }
  return dev;
}

}  // namespace pilepick::sensor_detail
