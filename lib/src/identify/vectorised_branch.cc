#include "frictune/identify/vectorised_branch.h"

#include <algorithm>
#include <cmath>

#include "vector_sincos.h"

namespace frictune {
namespace {

// Rows per step of the static model's cost: its intermediate arrays live on the stack.
constexpr Eigen::Index kChunk = 64;
using Chunk = Eigen::Array<double, Eigen::Dynamic, 1, Eigen::ColMajor, kChunk, 1>;

}  // namespace

StaticEffectOffsets::StaticEffectOffsets(const FrictionModel& model)
    : exponent(model.OffsetOf(EffectKind::kStribeckExponent)),
      quadratic(model.OffsetOf(EffectKind::kQuadraticViscous)),
      ripple(model.OffsetOf(EffectKind::kPositionRipple)),
      temperature(model.OffsetOf(EffectKind::kTemperature)),
      load(model.OffsetOf(EffectKind::kLoadDependent)),
      inertia(model.OffsetOf(EffectKind::kInertia)) {
  if (const Effect* effect = model.Find(EffectKind::kPositionRipple)) harmonics = effect->harmonics;
}

VectorisedBranch::VectorisedBranch(int branch, const std::vector<std::size_t>& rows,
                                   const ModelData& data, const FrictionModel& model)
    : branch_(branch), direction_(branch == 0 ? 1.0 : -1.0) {
  constexpr Eigen::Index kPacket = Eigen::internal::packet_traits<double>::size;
  rows_ = static_cast<Eigen::Index>(rows.size());
  const Eigen::Index padded = (rows_ + kPacket - 1) / kPacket * kPacket;
  // Padding: unit speed and zero signals keep every term finite, zero weight drops it.
  speed_.setOnes(padded);
  torque_.setZero(padded);
  weight_.setZero(padded);
  const StaticEffectOffsets at(model);
  const Effect* temperature = model.Find(EffectKind::kTemperature);
  if (at.exponent >= 0) log_speed_.setZero(padded);
  if (at.temperature >= 0) temperature_excess_.setZero(padded);
  if (at.load >= 0) load_.setZero(padded);
  if (at.ripple >= 0) angle_.setZero(padded);
  if (at.inertia >= 0) acceleration_.setZero(padded);
  for (Eigen::Index i = 0; i < rows_; ++i) {
    const FrictionSample& sample = data.samples[rows[i]];
    speed_[i] = direction_ * sample.speed;
    torque_[i] = direction_ * data.torque[rows[i]];
    weight_[i] = 1.0;
    if (at.exponent >= 0) log_speed_[i] = std::log(speed_[i]);
    if (at.temperature >= 0) {
      temperature_excess_[i] = sample.temperature - temperature->reference_temperature;
    }
    if (at.load >= 0) load_[i] = sample.load;
    if (at.ripple >= 0) angle_[i] = 2.0 * M_PI * sample.position;
    if (at.inertia >= 0) acceleration_[i] = direction_ * sample.acceleration;
  }
  speed_squared_ = speed_.square();
}

double VectorisedBranch::BaseCost(const double* p) const {
  if (rows_ == 0) return 0.0;
  const double inverse_vs_squared = 1.0 / (p[2] * p[2]);
  // eq. (28) in the branch's direction, squared and summed as in eq. (29). One fused
  // expression: Eigen evaluates it lazily, without a temporary array.
  return 0.5 * (weight_ * (torque_ - p[0] - p[3] * speed_ -
                           (p[1] - p[0]) * (-inverse_vs_squared * speed_squared_).exp())
                              .square())
                   .sum();
}

double VectorisedBranch::StaticCost(const StaticEffectOffsets& at, const double* p) const {
  if (rows_ == 0) return 0.0;
  const double* q = p + StribeckParameters::kPerBranch * branch_;
  const double inverse_vs_squared = 1.0 / (q[2] * q[2]);
  const double log_vs = at.exponent >= 0 ? std::log(q[2]) : 0.0;
  const Eigen::Index padded = speed_.size();
  double sum = 0.0;
  for (Eigen::Index start = 0; start < padded; start += kChunk) {
    const Eigen::Index n = std::min(kChunk, padded - start);
    const auto segment = [start, n](const Eigen::ArrayXd& column) {
      return column.segment(start, n);
    };
    // The branch's Stribeck coefficients as temperature and payload change them.
    Chunk coulomb = Chunk::Constant(n, q[0]);
    Chunk breakaway = Chunk::Constant(n, q[1]);
    Chunk viscous = Chunk::Constant(n, q[3]);
    if (at.temperature >= 0) {
      coulomb += p[at.temperature] * segment(temperature_excess_);
      viscous += p[at.temperature + 1] * segment(temperature_excess_);
    }
    if (at.load >= 0) {
      coulomb += p[at.load] * segment(load_);
      breakaway += p[at.load + 1] * segment(load_);
    }
    // (|v| / vs)^delta, or the paper's square.
    const Chunk shape =
        at.exponent >= 0
            ? Chunk((p[at.exponent + branch_] * (segment(log_speed_) - log_vs)).exp())
            : Chunk(inverse_vs_squared * segment(speed_squared_));
    Chunk model = coulomb + (breakaway - coulomb) * (-shape).exp() + viscous * segment(speed_);
    if (at.quadratic >= 0) model += p[at.quadratic + branch_] * segment(speed_squared_);
    if (at.inertia >= 0) model += p[at.inertia] * segment(acceleration_);
    if (at.ripple >= 0) {
      const Chunk phase = segment(angle_) / p[at.ripple];
      Chunk sin1(n), cos1(n);
      internal::SinCos(phase.data(), n, sin1.data(), cos1.data());
      // Harmonic k + 1 from k and the first by the angle-addition formulas: one sine and
      // one cosine a row for any number of harmonics.
      Chunk sin_k = sin1, cos_k = cos1;
      Chunk ripple = p[at.ripple + 1] * sin1 + p[at.ripple + 2] * cos1;
      for (int k = 2; k <= at.harmonics; ++k) {
        const Chunk next_sin = sin_k * cos1 + cos_k * sin1;
        cos_k = cos_k * cos1 - sin_k * sin1;
        sin_k = next_sin;
        ripple += p[at.ripple + 2 * k - 1] * sin_k + p[at.ripple + 2 * k] * cos_k;
      }
      model += direction_ * ripple;
    }
    sum += (segment(weight_) * (segment(torque_) - model).square()).sum();
  }
  return 0.5 * sum;
}

}  // namespace frictune
