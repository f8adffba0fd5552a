#include "src/identify/experiment_design.h"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <unistd.h>

#include "cartpole/core/error.h"
#include "cartpole/model/urdf_loader.h"
#include "cartpole/run/scenario_run.h"
#include "controllers/baselines/riccati.h"
#include "src/core/number_format.h"
#include "src/io/atomic_file.h"
#include "src/scenario/scenario.h"

namespace cartpole::identify {
namespace {

namespace fs = std::filesystem;

// The linear estimate aims this far inside the bound; each check that fails scales the amplitude
// by bound / measured times the same margin.
constexpr double kMargin = 0.8;
constexpr int kMaxRuns = 6;
constexpr double kMaxDuration = 3600.0;  // s

// A YAML double-quoted scalar: a user's path never breaks the file's structure.
std::string quoted(const std::string& text) {
  std::string q = "\"";
  for (char c : text) {
    if (c == '"' || c == '\\') q += '\\';
    q += c;
  }
  return q + "\"";
}

std::string scenario_text(const DesignOptions& o, const std::string& model_reference, double amplitude) {
  std::ostringstream s;
  s << "# An identification experiment (cartpole identify --design, docs/identification.md): LQR on the\n"
       "# model's nominal balances the pole from rest while controller type lqr_excited adds a known\n"
       "# excitation to the commanded force, which telemetry.csv records as force_command.\n";
  if (o.excitation == ExcitationSignal::chirp) {
    s << "# chirp: e(t) = A sin(2 pi (f0 t + (f1 - f0) t^2 / (2 T))), f0 0.2 Hz to f1 5 Hz over T = the duration.\n";
  } else {
    s << "# prbs: e(t) = +-A, a 10-bit maximum-length sequence (LFSR taps 10 and 7), each bit held 0.1 s.\n";
  }
  s << "# Run it: cartpole run THIS_FILE --out RUN; then: cartpole identify --model URDF --log RUN --out FIT.\n"
       "# On hardware: the same law and excitation, logging t, the commanded force, x and theta (CSV).\n"
       "name: identification_experiment\n"
       "description: LQR plus a "
    << to_string(o.excitation) << " excitation of " << format_double(amplitude) << " N for system identification\n"
    << "model: " << quoted(model_reference) << "\n"
    << "plant: {engine: bullet, integrator: rk4, dt: 0.001}\n"
       "gravity: 9.8\n"
       "initial_state: {x: 0.0, x_dot: 0.0, theta: 0.0, theta_dot: 0.0}\n"
    << "duration: " << format_double(o.duration) << "\n"
    << "seed: " << o.seed << "\n"
    << "controller:\n"
       "  type: lqr_excited\n"
       "  rate_hz: 1000\n"
       "  design: continuous\n"
       "  q_x: 100\n"
       "  q_x_dot: 10\n"
       "  q_theta: 100\n"
       "  q_theta_dot: 1\n"
       "  r: 0.1\n"
    << "  excitation: " << to_string(o.excitation) << "\n"
    << "  excitation_amplitude: " << format_double(amplitude) << "\n";
  if (o.excitation == ExcitationSignal::chirp) {
    s << "  chirp_start_hz: 0.2\n  chirp_end_hz: 5\n  chirp_sweep_time: " << format_double(o.duration) << "\n";
  } else {
    s << "  prbs_bit_time: 0.1\n  prbs_seed: " << (o.seed % 1023) + 1 << "\n";
  }
  return s.str();
}

// The scenario file while it is checked: beside `out`, so its relative model path resolves as it
// will there; removed whatever happens.
class DraftFile {
 public:
  explicit DraftFile(const fs::path& out) : path_(out.string() + ".draft-" + std::to_string(::getpid()) + ".yaml") {}
  ~DraftFile() {
    std::error_code ec;
    fs::remove(path_, ec);
  }
  void write(const std::string& text) {
    std::ofstream f(path_, std::ios::binary | std::ios::trunc);
    f << text;
    if (!f.flush()) throw Error(path_.string() + ": cannot write the draft scenario");
  }
  const fs::path& path() const { return path_; }

 private:
  fs::path path_;
};

// A chosen amplitude a user can read and type: three significant digits, rounded toward zero.
double three_digits_down(double value) {
  const double unit = std::pow(10.0, std::floor(std::log10(value)) - 2.0);
  return std::floor(value / unit) * unit;
}

double max_abs_theta(const ScenarioRun& run) {
  double m = 0.0;
  for (const JointState& q : run.result.tape.true_state) m = std::max(m, std::abs(q.theta));
  return m;
}

}  // namespace

DesignResult design_experiment(const DesignOptions& o) {
  if (!(std::isfinite(o.theta_bound) && o.theta_bound > 0.0 && o.theta_bound <= kMaxThetaBound)) {
    throw Error("--theta-bound: expected a bound on |theta| in (0, " + format_double(kMaxThetaBound) + "] rad, got " +
                format_double(o.theta_bound));
  }
  if (!(std::isfinite(o.duration) && o.duration >= 1.0 && o.duration <= kMaxDuration)) {
    throw Error("--duration: expected 1 .. " + format_double(kMaxDuration) + " s, got " + format_double(o.duration));
  }
  if (o.amplitude && !(std::isfinite(*o.amplitude) && *o.amplitude > 0.0)) {
    throw Error("--amplitude: expected a force > 0 N, got " + format_double(*o.amplitude));
  }
  const fs::path out = fs::absolute(o.out);
  if (fs::is_directory(out)) throw Error(o.out + ": is a directory (--design writes a scenario file, e.g. experiment.yaml)");
  if (!fs::is_directory(out.parent_path())) throw Error(o.out + ": no such directory: " + out.parent_path().string());
  for (unsigned char c : o.model_path) {
    if (c < 0x20 || c == 0x7f) throw Error("--model: the path has a control character, which a scenario file cannot name");
  }
  load_model(o.model_path);  // a bad --model is named as such, before any scenario is made of it
  const fs::path model = fs::absolute(o.model_path);
  // Relative when the two share a directory below the root (a project moved as a whole), else
  // absolute.
  std::error_code ec;
  fs::path reference = fs::relative(model, out.parent_path(), ec);
  const auto top = [](const fs::path& p) { return p.relative_path().empty() ? fs::path() : *p.relative_path().begin(); };
  if (ec || reference.empty() || top(model) != top(out.parent_path())) reference = model;

  DesignResult r;
  DraftFile draft(out);
  // The linearized closed loop: LQR on the nominal at the control period, the excitation of 1 N.
  draft.write(scenario_text(o, reference.string(), 1.0));
  {
    const CompiledScenario unit = compile_scenario(draft.path().string());
    const std::unique_ptr<Controller> made = unit->controller->make();
    const auto* controller = dynamic_cast<const ExcitedLqrController*>(made.get());
    if (controller == nullptr) throw Error("identify --design: the designed controller is not lqr_excited");
    const double period = 1.0 / unit->control_rate_hz;
    Eigen::MatrixXd Ad, Bd;
    discretize_zero_order_hold(controller->lqr().linear_model().A, controller->lqr().linear_model().B, period, Ad, Bd);
    const Eigen::RowVector4d K = controller->lqr().gain();
    for (int i = 0; i < 4; ++i) r.gain[static_cast<size_t>(i)] = K[i];
    Eigen::Vector4d s = Eigen::Vector4d::Zero();
    const long long updates = std::llround(o.duration / period);
    for (long long k = 0; k < updates; ++k) {
      const double force = -(K * s)(0) + controller->excitation().at(k);
      s = Ad * s + Bd * force;
      r.linear_theta_per_newton = std::max(r.linear_theta_per_newton, std::abs(s[2]));
    }
  }
  r.amplitude_given = o.amplitude.has_value();
  double amplitude = o.amplitude.value_or(three_digits_down(kMargin * o.theta_bound / r.linear_theta_per_newton));
  for (;;) {
    r.scenario_text = scenario_text(o, reference.string(), amplitude);
    draft.write(r.scenario_text);
    const ScenarioRun run = run_scenario(compile_scenario(draft.path().string()));
    ++r.runs;
    r.max_theta = max_abs_theta(run);
    const bool holds = run.result.status == RunStatus::completed && r.max_theta < o.theta_bound;
    if (holds) break;
    const double suggestion = kMargin * amplitude * o.theta_bound / std::max(r.max_theta, o.theta_bound);
    if (r.amplitude_given) {
      throw Error("--amplitude " + format_double(amplitude) + ": the designed run on " + o.model_path + " reaches |theta| = " +
                  format_audit_number(r.max_theta) + " rad (" + to_string(run.result.status) + "), above --theta-bound " +
                  format_double(o.theta_bound) + " rad; about " + format_audit_number(suggestion) +
                  " N keeps it (or leave --amplitude out to have it chosen)");
    }
    if (r.runs == kMaxRuns) {
      throw Error("--theta-bound " + format_double(o.theta_bound) + ": no amplitude found that keeps |theta| below it in " +
                  std::to_string(kMaxRuns) + " runs (the last, " + format_audit_number(amplitude) + " N, reached " +
                  format_audit_number(r.max_theta) + " rad)");
    }
    amplitude = three_digits_down(suggestion);
  }
  r.amplitude = amplitude;
  std::ostringstream header;
  header << "# Amplitude " << format_double(amplitude) << " N (" << (r.amplitude_given ? "given" : "chosen")
         << "): the linearized closed loop gives " << format_audit_number(r.linear_theta_per_newton)
         << " rad of |theta| per N; this scenario run on Bullet with the model as given reaches max |theta| "
         << format_audit_number(r.max_theta) << " rad < the bound " << format_double(o.theta_bound) << " rad.\n"
         << "# LQR gain K on (x, x_dot, theta, theta_dot): F = -K s + e(t), K = [" << format_audit_number(r.gain[0]) << ", "
         << format_audit_number(r.gain[1]) << ", " << format_audit_number(r.gain[2]) << ", " << format_audit_number(r.gain[3])
         << "]\n";
  r.scenario_text = header.str() + r.scenario_text;
  write_file_atomically(out.string(), r.scenario_text);
  return r;
}

}  // namespace cartpole::identify
