#include "src/margins/loop_margins.h"

#include <Eigen/Dense>
#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include "controllers/baselines/riccati.h"
#include "cartpole/core/error.h"
#include "src/core/number_format.h"

namespace cartpole {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr int kSweepPoints = 20000;
constexpr double kLowestFraction = 1e-7;  // of the Nyquist frequency: the sweep's start
constexpr double kLargestGain = 1e9;

int delay_of(const SampledLoop& loop, Eigen::Index i) {
  return loop.delay_steps.empty() ? 0 : loop.delay_steps[static_cast<size_t>(i)];
}

// Γ(h) = ∫_0^h e^{As} ds B and e^{Ah}, from the same block exponential as the ZOH.
void hold_over(const SampledLoop& loop, double h, Eigen::MatrixXd& Phi, Eigen::VectorXd& Gamma) {
  const Eigen::Index n = loop.A.rows();
  if (h <= 0.0) {
    Phi = Eigen::MatrixXd::Identity(n, n);
    Gamma = Eigen::VectorXd::Zero(n);
    return;
  }
  Eigen::MatrixXd Bd;
  discretize_zero_order_hold(loop.A, loop.B, h, Phi, Bd);
  Gamma = Bd.col(0);
}

double wrap_to_pi(double angle) {
  double a = std::fmod(angle + kPi, 2.0 * kPi);
  if (a < 0.0) a += 2.0 * kPi;
  return a - kPi;
}

// Bisection of a sign change of f on [a, b] (f(a), f(b) of opposite signs) to machine precision.
template <typename F>
double refine_root(F f, double a, double b) {
  double fa = f(a);
  for (int i = 0; i < 200 && b - a > 1e-15 * std::max(1.0, std::abs(b)); ++i) {
    const double m = 0.5 * (a + b);
    const double fm = f(m);
    if ((fm < 0.0) == (fa < 0.0)) {
      a = m;
      fa = fm;
    } else {
      b = m;
    }
  }
  return 0.5 * (a + b);
}

}  // namespace

SampledLoop make_sampled_loop(const Eigen::MatrixXd& A, const Eigen::VectorXd& B, const Eigen::RowVectorXd& K,
                              double period, std::vector<int> delay_steps) {
  const Eigen::Index n = A.rows();
  if (n == 0 || A.cols() != n || B.size() != n || K.size() != n) {
    throw Error("loop margins: expected A n×n, B n and K 1×n with n >= 1, got A " + std::to_string(A.rows()) + "×" +
                std::to_string(A.cols()) + ", B " + std::to_string(B.size()) + ", K " + std::to_string(K.size()));
  }
  if (!(period > 0.0) || !std::isfinite(period)) {
    throw Error("loop margins: the period must be a positive number of seconds, got " + format_double(period));
  }
  if (!delay_steps.empty() && static_cast<Eigen::Index>(delay_steps.size()) != n) {
    throw Error("loop margins: expected one delay per state channel (" + std::to_string(n) + "), got " +
                std::to_string(delay_steps.size()));
  }
  for (const int d : delay_steps) {
    if (d < 0) throw Error("loop margins: a channel delay of " + std::to_string(d) + " periods (expected >= 0)");
  }
  SampledLoop loop;
  loop.A = A;
  loop.B = B;
  loop.K = K;
  loop.period = period;
  loop.delay_steps = std::move(delay_steps);
  Eigen::MatrixXd Bd;
  discretize_zero_order_hold(A, B, period, loop.Ad, Bd);
  loop.Bd = Bd.col(0);
  return loop;
}

std::complex<double> loop_response(const SampledLoop& loop, double omega) {
  const Eigen::Index n = loop.A.rows();
  const std::complex<double> z = std::polar(1.0, omega * loop.period);
  const Eigen::MatrixXcd M = z * Eigen::MatrixXcd::Identity(n, n) - loop.Ad.cast<std::complex<double>>();
  const Eigen::VectorXcd G = M.partialPivLu().solve(loop.Bd.cast<std::complex<double>>());
  std::complex<double> L = 0.0;
  for (Eigen::Index i = 0; i < n; ++i) L += loop.K[i] * G[i] * std::pow(z, -delay_of(loop, i));
  return L;
}

double closed_loop_spectral_radius(const SampledLoop& loop, double gain, double input_delay) {
  // State: x_k, x_{k-1}..x_{k-Mx} (for the channel delays), u_{k-1}..u_{k-Mu} (for the input
  // delay τ = qT + ρ: over [kT, kT+ρ) the plant gets u_{k-q-1}, over [kT+ρ, (k+1)T) u_{k-q}).
  const Eigen::Index n = loop.A.rows();
  int Mx = 0;
  for (Eigen::Index i = 0; i < n; ++i) Mx = std::max(Mx, delay_of(loop, i));
  const double periods = input_delay / loop.period;
  int q = static_cast<int>(std::floor(periods + 1e-12));
  double rho = (periods - q) * loop.period;
  if (rho < 1e-12 * loop.period) rho = 0.0;
  const int Mu = q + 1;
  const Eigen::Index size = n * (Mx + 1) + Mu;
  const Eigen::Index u0 = n * (Mx + 1);  // index of u_{k-1}
  // u_k = F z: the sensed channel i is x_{k-d_i}[i].
  Eigen::RowVectorXd F = Eigen::RowVectorXd::Zero(size);
  for (Eigen::Index i = 0; i < n; ++i) F[n * delay_of(loop, i) + i] = -gain * loop.K[i];
  // The held input u_{k-j} as a row over the state (j = 0: u_k itself).
  auto input_row = [&](int j) -> Eigen::RowVectorXd {
    if (j == 0) return F;
    Eigen::RowVectorXd r = Eigen::RowVectorXd::Zero(size);
    r[u0 + j - 1] = 1.0;
    return r;
  };
  Eigen::MatrixXd Phi_late, Phi_rho;
  Eigen::VectorXd Gamma_late, Gamma_rho;
  hold_over(loop, loop.period - rho, Phi_late, Gamma_late);  // the part under u_{k-q}
  hold_over(loop, rho, Phi_rho, Gamma_rho);                  // the part under u_{k-q-1}
  Eigen::MatrixXd T = Eigen::MatrixXd::Zero(size, size);
  T.block(0, 0, n, n) = loop.Ad;
  T.topRows(n) += Gamma_late * input_row(q);
  if (rho > 0.0) T.topRows(n) += (Phi_late * Gamma_rho) * input_row(q + 1);
  for (int i = 1; i <= Mx; ++i) T.block(n * i, n * (i - 1), n, n) = Eigen::MatrixXd::Identity(n, n);
  T.row(u0) = F;
  for (int j = 1; j < Mu; ++j) T(u0 + j, u0 + j - 1) = 1.0;
  const Eigen::VectorXcd eigenvalues = T.eigenvalues();
  double radius = 0.0;
  for (Eigen::Index i = 0; i < eigenvalues.size(); ++i) radius = std::max(radius, std::abs(eigenvalues[i]));
  return radius;
}

LoopMargins compute_loop_margins(const SampledLoop& loop) {
  const double nominal_radius = closed_loop_spectral_radius(loop, 1.0);
  if (!(nominal_radius < 1.0 - 1e-9)) {
    throw Error("loop margins: the nominal closed loop is not stable (spectral radius " +
                format_double(nominal_radius) + " >= 1), so it has no margins");
  }
  LoopMargins m;
  const double nyquist = kPi / loop.period;
  // Log-spaced sweep, the last point exactly at Nyquist (where L is real).
  std::vector<double> w(kSweepPoints);
  std::vector<std::complex<double>> L(kSweepPoints);
  const double lowest = std::log(nyquist * kLowestFraction);
  for (int i = 0; i < kSweepPoints; ++i) {
    w[static_cast<size_t>(i)] =
        i + 1 == kSweepPoints ? nyquist : std::exp(lowest + (std::log(nyquist) - lowest) * i / (kSweepPoints - 1));
    L[static_cast<size_t>(i)] = loop_response(loop, w[static_cast<size_t>(i)]);
  }
  m.frequency_points = kSweepPoints;

  // Gain margins: where Im L changes sign with Re L < 0, g = -1/Re L; and at Nyquist.
  std::vector<double> candidates;
  auto add_candidate = [&](std::complex<double> value) {
    if (value.real() < 0.0) candidates.push_back(-1.0 / value.real());
  };
  for (size_t i = 0; i + 1 < w.size(); ++i) {
    if ((L[i].imag() < 0.0) != (L[i + 1].imag() < 0.0)) {
      const double root = refine_root([&](double x) { return loop_response(loop, x).imag(); }, w[i], w[i + 1]);
      add_candidate(loop_response(loop, root));
    }
  }
  add_candidate(L.back());
  // At ω = 0 (z = 1) L is real too, unless the plant has a pole there (the cart's free motion).
  if (const Eigen::Index n = loop.A.rows();
      std::abs((Eigen::MatrixXd::Identity(n, n) - loop.Ad).determinant()) > 1e-12) {
    add_candidate(loop_response(loop, 0.0));
  }
  std::sort(candidates.begin(), candidates.end());
  // Each candidate changes stability only if the loop just beyond it is unstable.
  for (const double g : candidates) {
    if (g > 1.0 && g < kLargestGain && closed_loop_spectral_radius(loop, g * (1.0 + 1e-7)) >= 1.0) {
      m.gain_up = g;
      break;
    }
  }
  for (auto it = candidates.rbegin(); it != candidates.rend(); ++it) {
    if (*it < 1.0 && closed_loop_spectral_radius(loop, *it * (1.0 - 1e-7)) >= 1.0) {
      m.gain_down = *it;
      break;
    }
  }

  // Phase and delay margins at the gain crossovers |L| = 1.
  for (size_t i = 0; i + 1 < w.size(); ++i) {
    if ((std::abs(L[i]) < 1.0) != (std::abs(L[i + 1]) < 1.0)) {
      const double wc =
          refine_root([&](double x) { return std::log(std::abs(loop_response(loop, x))); }, w[i], w[i + 1]);
      const double to_minus_one = wrap_to_pi(std::arg(loop_response(loop, wc)) + kPi);  // lag needed, (-π, π]
      const double phase = std::abs(to_minus_one) * 180.0 / kPi;
      if (!m.phase_margin_deg || phase < *m.phase_margin_deg) {
        m.phase_margin_deg = phase;
        m.phase_crossover = wc;
      }
      const double lag = to_minus_one >= 0.0 ? to_minus_one : to_minus_one + 2.0 * kPi;
      const double delay = lag / wc;
      if (!m.delay_margin || delay < *m.delay_margin) {
        m.delay_margin = delay;
        m.delay_crossover = wc;
      }
    }
  }

  // Disk margin: the peak of |S - 1/2| over the sweep, refined by golden-section search around it.
  auto balanced = [&](double x) { return std::abs(1.0 / (1.0 + loop_response(loop, x)) - 0.5); };
  size_t peak = 0;
  double peak_value = 0.0;
  for (size_t i = 0; i < w.size(); ++i) {
    const double v = std::abs(1.0 / (1.0 + L[i]) - 0.5);
    if (v > peak_value) {
      peak_value = v;
      peak = i;
    }
  }
  double a = w[peak > 0 ? peak - 1 : 0], b = w[std::min(peak + 1, w.size() - 1)];
  const double ratio = 0.5 * (std::sqrt(5.0) - 1.0);
  for (int i = 0; i < 100 && b - a > 1e-14 * b; ++i) {
    const double c = b - ratio * (b - a), d = a + ratio * (b - a);
    if (balanced(c) > balanced(d)) {
      b = d;
    } else {
      a = c;
    }
  }
  peak_value = std::max(peak_value, balanced(0.5 * (a + b)));
  m.disk_alpha = 1.0 / peak_value;
  const double alpha = m.disk_alpha;
  m.disk_gain_low = std::max(0.0, (2.0 - alpha) / (2.0 + alpha));
  m.disk_gain_high = alpha < 2.0 ? (2.0 + alpha) / (2.0 - alpha) : std::numeric_limits<double>::infinity();
  m.disk_phase_deg = 2.0 * std::atan(alpha / 2.0) * 180.0 / kPi;
  return m;
}

}  // namespace cartpole
