#include "nico/sim/gyro.hpp"

#include <mujoco/mujoco.h>

#include <stdexcept>

#include "nico/sim/world.hpp"

namespace nico::sim {

Gyro::Gyro(const World& world, GyroOptions options, uint64_t seed) : world_(world), rng_(seed) { set_options(options); }

void Gyro::set_options(const GyroOptions& options) {
  if (!(options.noise_std >= 0) || !options.bias.allFinite())
    throw std::invalid_argument("gyro: noise_std must be >= 0 and the bias finite");
  const mjModel* m = world_.mj_model();
  const int id = mj_name2id(m, mjOBJ_SENSOR, options.sensor.c_str());
  if (id < 0 || m->sensor_type[id] != mjSENS_GYRO)
    throw std::out_of_range("model has no gyro sensor '" + options.sensor + "'");
  address_ = m->sensor_adr[id];
  options_ = options;
}

Eigen::Vector3d Gyro::true_angular_velocity() const {
  return Eigen::Map<const Eigen::Vector3d>(world_.mj_data()->sensordata + address_);
}

void Gyro::accumulate() {
  rate_sum_ += true_angular_velocity();
  ++rate_count_;
}

void Gyro::sample(int64_t utime) {
  std::normal_distribution<double> noise(0.0, 1.0);
  latest_.utime = utime;
  latest_.angular_velocity =
      (rate_count_ > 0 ? Eigen::Vector3d(rate_sum_ / rate_count_) : true_angular_velocity()) + options_.bias;
  rate_sum_.setZero();
  rate_count_ = 0;
  if (options_.noise_std > 0)
    for (int i = 0; i < 3; ++i) latest_.angular_velocity[i] += options_.noise_std * noise(rng_);
}

}  // namespace nico::sim
