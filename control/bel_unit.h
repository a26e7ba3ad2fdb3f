#pragma once
/// \file
/// The Brain Emotional Learning (BEL) unit of the seed (eqs. 2.8-2.13 = 6.4-6.9): the hot loop of
/// the BELBIC controller, the BEL path planner and the flocking agents. Header-only and
/// allocation-free; one unit is a few dozen doubles.

#include <Eigen/Core>
#include <algorithm>
#include <cstdint>
#include <type_traits>

namespace limbic {

/// Learning rates of one BEL unit: K_v (amygdala and thalamic weights) and K_w (orbitofrontal).
struct BelLearningRates {
  double amygdala = 0.0;       ///< K_v of eq. 2.11 / 6.7
  double orbitofrontal = 0.0;  ///< K_w of eq. 2.12 / 6.8
};

/// A BEL unit with N sensory inputs SI_1..SI_N and one emotional signal ES.
///
///   A_l  = V_l·SI_l                         (2.9)
///   OC_l = W_l·SI_l                         (2.10)
///   A_th = V_th·max_l SI_l                  (2.13)
///   MO   = Σ A_l + A_th − Σ OC_l            (2.8 with the thalamic node of 2.13)
///   ΔV_l = K_v·SI_l·max(0, ES − A)          (2.11), A = Σ A_l + A_th; ΔV_th alike with max SI
///   ΔW_l = K_w·SI_l·(MO − ES)               (2.12)
///
/// The orbitofrontal output is W×SI. Eq. 6.10 writes the control law with W×ES, but eq. 2.18,
/// Algorithm 5 and both convergence proofs use W×SI, so this unit uses W×SI.
///
/// Invariants: weights start at 0 (Algorithms 1 and 5); `step` computes MO with the weights
/// *before* the update, as Algorithm 1 does; no allocation ever.
template <int N>
class BelUnit {
  static_assert(N >= 1, "a BEL unit needs at least one sensory input");

 public:
  using Inputs = Eigen::Matrix<double, N, 1>;

  explicit BelUnit(BelLearningRates rates = {}) : rates_(rates) { reset(); }

  /// Weights back to 0 and the learning-rate report cleared.
  void reset() {
    amygdala_weights_.setZero();
    orbitofrontal_weights_.setZero();
    thalamic_weight_ = 0.0;
    last_update_contracting_ = true;
    learning_rate_violations_ = 0;
  }

  /// Model output MO for `si` with the current weights (no learning).
  double output(const Inputs& si) const {
    return amygdalaOutput(si, si.maxCoeff()) - orbitofrontal_weights_.dot(si);
  }

  /// One iteration of Algorithm 1: returns MO for `si`, then learns from `es`.
  double step(const Inputs& si, double es) {
    const double thalamic_input = si.maxCoeff();
    const double amygdala = amygdalaOutput(si, thalamic_input);
    const double mo = amygdala - orbitofrontal_weights_.dot(si);
    checkLearningRates(si, thalamic_input);
    // eq. 2.11 / 6.7: the amygdala only learns upwards; learning stops when ES < A.
    const double amygdala_gain = rates_.amygdala * std::max(0.0, es - amygdala);
    amygdala_weights_ += amygdala_gain * si;
    thalamic_weight_ += amygdala_gain * thalamic_input;
    // eq. 2.12 / 6.8: the orbitofrontal cortex inhibits whatever MO has in excess of ES.
    orbitofrontal_weights_ += (rates_.orbitofrontal * (mo - es)) * si;
    return mo;
  }

  /// Scalar convenience for single-input units (N == 1).
  template <int M = N, typename = std::enable_if_t<M == 1>>
  double step(double si, double es) {
    return step(Inputs::Constant(si), es);
  }

  const Inputs& amygdalaWeights() const { return amygdala_weights_; }
  const Inputs& orbitofrontalWeights() const { return orbitofrontal_weights_; }
  double thalamicWeight() const { return thalamic_weight_; }
  const BelLearningRates& learningRates() const { return rates_; }

  /// Theorem 1: the weight errors contract when |1 − K·SI²| < 1. For the vector unit the step
  /// is an LMS update whose contraction factor is 1 − K·‖x‖², with x the inputs seen by the
  /// weights (the amygdala also sees the thalamic input max SI). True when the last `step`
  /// satisfied 0 < K·‖x‖² < 2 for both rates, or did not learn at all (SI = 0).
  bool lastUpdateContracting() const { return last_update_contracting_; }
  /// Number of `step` calls since `reset` whose rates broke Theorem 1's condition.
  std::uint64_t learningRateViolations() const { return learning_rate_violations_; }

 private:
  double amygdalaOutput(const Inputs& si, double thalamic_input) const {
    return amygdala_weights_.dot(si) + thalamic_weight_ * thalamic_input;
  }

  void checkLearningRates(const Inputs& si, double thalamic_input) {
    const double si_squared = si.squaredNorm();
    const double amygdala_factor = rates_.amygdala * (si_squared + thalamic_input * thalamic_input);
    const double orbitofrontal_factor = rates_.orbitofrontal * si_squared;
    last_update_contracting_ = amygdala_factor < 2.0 && orbitofrontal_factor < 2.0;
    learning_rate_violations_ += last_update_contracting_ ? 0 : 1;
  }

  BelLearningRates rates_;
  Inputs amygdala_weights_;
  Inputs orbitofrontal_weights_;
  double thalamic_weight_ = 0.0;
  bool last_update_contracting_ = true;
  std::uint64_t learning_rate_violations_ = 0;
};

}  // namespace limbic
