#include "src/margins/lyapunov_region.h"

#include <Eigen/Cholesky>
#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <limits>
#include <random>

#include "cartpole/core/error.h"

namespace cartpole {

Eigen::Vector4d cart_pole_derivative(const NominalCartPole& p, const Eigen::Vector4d& s, double force) {
  // [M+m, m l cos θ; m l cos θ, I + m l²] [ẍ; θ̈] = [F + m l θ̇² sin θ; m g l sin θ]
  // (θ toward +x, cartpole/controllers/baselines/cart_pole_linear_model.h at θ = 0).
  const double m = p.pole_mass, l = p.pole_com_distance;
  const double c = std::cos(s[2]), sn = std::sin(s[2]);
  const double a11 = p.cart_mass + m, a12 = m * l * c, a22 = p.pole_inertia_com + m * l * l;
  const double r1 = force + m * l * s[3] * s[3] * sn, r2 = m * p.gravity * l * sn;
  const double det = a11 * a22 - a12 * a12;
  return {s[1], (a22 * r1 - a12 * r2) / det, s[3], (a11 * r2 - a12 * r1) / det};
}

LyapunovRegion lyapunov_region(const NominalCartPole& plant, const Eigen::Matrix4d& P, const std::array<double, 4>& gain,
                               double force_limit, int directions, int radii) {
  const Eigen::LLT<Eigen::Matrix4d> llt(P);
  if (llt.info() != Eigen::Success) throw Error("Lyapunov estimate: the Riccati solution is not positive definite");
  const Eigen::Matrix4d L = llt.matrixL();
  const Eigen::Matrix4d to_state = L.transpose().inverse();  // u with |u| = 1 -> s with V(s) = 1
  const Eigen::RowVector4d K(gain[0], gain[1], gain[2], gain[3]);
  auto vdot = [&](const Eigen::Vector4d& s) {
    const double force = std::clamp(-(K * s)(0), -force_limit, force_limit);
    return 2.0 * s.dot(P * cart_pole_derivative(plant, s, force));
  };
  // Radii up to V of a pole lying flat (θ = π/2) times 100, down 1e5 from there.
  const double r_high = 10.0 * std::sqrt(P(2, 2)) * (3.14159265358979323846 / 2.0);
  const double r_low = r_high * 1e-5;
  const double ratio = std::pow(r_high / r_low, 1.0 / (radii - 1));
  std::mt19937_64 rng(22);
  std::normal_distribution<double> normal(0.0, 1.0);
  double level = r_high * r_high;
  for (int d = 0; d < directions; ++d) {
    Eigen::Vector4d u(normal(rng), normal(rng), normal(rng), normal(rng));
    u.normalize();
    const Eigen::Vector4d unit = to_state * u;
    double previous = 0.0;
    double r = r_low;
    for (int i = 0; i < radii && r * r < level; ++i, r *= ratio) {
      if (vdot(r * unit) >= 0.0) {
        // Refine between the last negative radius and this one.
        double lo = previous, hi = r;
        for (int k = 0; k < 30; ++k) {
          const double mid = 0.5 * (lo + hi);
          (vdot(mid * unit) >= 0.0 ? hi : lo) = mid;
        }
        level = std::min(level, hi * hi);
        break;
      }
      previous = r;
    }
  }
  return LyapunovRegion{P, level, directions, radii};
}

double lyapunov_radius(const LyapunovRegion& region, const Eigen::Vector4d& base, int a, int b, double da, double db) {
  Eigen::Vector4d d = Eigen::Vector4d::Zero();
  d[a] = da;
  d[b] = db;
  // (base + r d)^T P (base + r d) = c: r² d'Pd + 2 r b'Pd + b'Pb - c = 0, the positive root.
  const double qa = d.dot(region.P * d), qb = 2.0 * base.dot(region.P * d), qc = base.dot(region.P * base) - region.level;
  if (qc > 0.0 || qa <= 0.0) return 0.0;
  return (-qb + std::sqrt(qb * qb - 4.0 * qa * qc)) / (2.0 * qa);
}

}  // namespace cartpole
