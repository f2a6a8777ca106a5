// fit/fit_ceres.cpp: the Ceres adapter of fit/fit.h (fit_solve), the only C++ file of fit/.
//
// How the problem is put to Ceres:
// - One parameter block of size 1 per fitted quantity, holding value / scale (so that all are O(1)),
//   with the bounds scaled alike.
// - The forward model runs once per trace and evaluation point, not once per residual block: an
//   EvaluationCallback computes, for every trace, the model at the point and (when Ceres asks for
//   Jacobians) its finite-difference derivatives; the cost functions only copy from that cache. The cache
//   is keyed on the parameter values themselves, so a repeated point costs no model call.
// - Without a robust loss each trace is one residual block; with one, every sample is its own block, so
//   that the loss acts on each residual (Ceres applies a loss to a block's squared norm).
// - Covariance: ceres::Covariance (DENSE_SVD) at the solution; the rank of the scaled Jacobian is
//   checked first (Eigen), so that a rank-deficient problem is reported with the parameters spanning the
//   null space instead of failing.
// Every entry point catches all exceptions; arguments are validated in fit.c and here before Ceres sees
// them (its CHECKs abort the process).
#include <ceres/ceres.h>

#include <Eigen/Dense>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <exception>
#include <limits>
#include <memory>
#include <new>
#include <string>
#include <vector>

#include "base/error.h"
#include "fit/fit_internal.h"

namespace {

// base/error.h's err_set with the status kept as fit_status (C++ does not convert an int to an enum).
template <typename... Args>
fit_status Fail(char *msg, size_t size, fit_status status, const char *fmt, Args... args) {
  return static_cast<fit_status>(err_set(msg, size, status, fmt, args...));
}

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// One fitted quantity: a model parameter, or a trace's time offset or baseline.
struct Var {
  fit_estimate_kind kind;
  size_t index;       // model parameter (FIT_EST_MODEL) or trace (the others)
  double scale;       // SI value = x * scale
  double step;        // finite-difference step in x while iterating
  double final_step;  // and of the central differences at the solution (re-chosen there: Restep)
  bool own_step;      // the step was given (fit_parameter.step, fit_trace.offset_step): never re-chosen
  double lower, upper;  // bounds in x
};

// The model and its derivatives for one trace at the cached point.
struct TraceCache {
  std::vector<size_t> vars;  // the Vars this trace depends on (all model parameters, its own offset)
  std::vector<double> model; // n values at the point, baseline included
  std::vector<double> pure;  // the forward model's n values at the point (no baseline)
  std::vector<double> jac;   // n x vars.size(), column j at [j * n]: d model / d x
  std::vector<double> plus, minus;
};

class Shared : public ceres::EvaluationCallback {
 public:
  Shared(fit_problem *p, std::vector<Var> vars) : p_(p), vars_(std::move(vars)) {
    x.resize(vars_.size());
    for (const Var &var : vars_) base_final_.push_back(var.final_step);
    values_.resize(p->param_count);
    caches_.resize(p->trace_count);
    for (size_t k = 0; k < p->trace_count; k++) {
      TraceCache &c = caches_[k];
      for (size_t v = 0; v < vars_.size(); v++)
        if (vars_[v].kind == FIT_EST_MODEL || vars_[v].index == k) c.vars.push_back(v);
      // the trace's own first: a model that caches its last run serves them without a new run
      std::stable_partition(c.vars.begin(), c.vars.end(),
                            [this](size_t v) { return vars_[v].kind != FIT_EST_MODEL; });
      size_t n = p->traces[k].n;
      c.model.resize(n);
      c.pure.resize(n);
      c.jac.resize(n * c.vars.size());
      c.plus.resize(n);
      c.minus.resize(n);
    }
  }

  void PrepareForEvaluation(bool jacobians, bool /*new_evaluation_point*/) override { Evaluate(jacobians); }

  // From now on Jacobians are central with the final steps `steps` (scaled, one per variable).
  void SetFinalSteps(const std::vector<double> &steps) {
    final_ = true;
    have_jac_ = false;
    for (size_t v = 0; v < vars_.size(); v++) vars_[v].final_step = steps[v];
  }

  // From now on Jacobians are central with the final steps, chosen again at the current point x (the
  // solution): relative to each estimate instead of its start value, times `multiplier`.
  void UseFinalSteps(double multiplier) {
    final_ = true;
    have_jac_ = false;
    for (size_t v = 0; v < vars_.size(); v++) {
      Var &var = vars_[v];
      if (var.own_step || var.kind != FIT_EST_MODEL) {
        var.final_step = base_final_[v] * multiplier;
        continue;
      }
      double magnitude = std::fabs(x[v]) > 1e-3 ? std::fabs(x[v]) : 1.0;
      var.final_step = p_->options.covariance_step * magnitude * multiplier;
    }
  }

  // Brings the cache to the point x (with derivatives if asked); returns false when the model fails.
  bool Evaluate(bool jacobians) {
    if (!(have_center_ && x == center_key_)) {
      have_center_ = true;
      have_jac_ = false;
      center_key_ = x;
      center_ok_ = Center();
    }
    if (!center_ok_) return false;
    if (jacobians && !have_jac_) {
      have_jac_ = true;
      jac_ok_ = Derivatives();
    }
    return !jacobians || jac_ok_;
  }

  bool center_ok() const { return center_ok_; }
  bool jac_ok() const { return have_jac_ && jac_ok_; }
  const std::string &error() const { return error_; }
  const TraceCache &cache(size_t k) const { return caches_[k]; }
  const std::vector<Var> &vars() const { return vars_; }

  // SI value of var v at x.
  double Value(size_t v) const { return x[v] * vars_[v].scale; }

  std::vector<double> x;  // the solver's variables: Ceres' parameter blocks point into it

 private:
  // Model parameter values, and the offset and baseline of trace k, at the variables xs.
  double Fill(const std::vector<double> &xs, size_t k, double *b = nullptr, double *slope = nullptr) {
    const fit_trace_rec &t = p_->traces[k];
    for (size_t j = 0; j < p_->param_count; j++) values_[j] = p_->params[j].value;
    double tau = t.offset, b0 = t.baseline_offset, b1 = t.baseline_drift;
    for (size_t v = 0; v < vars_.size(); v++) {
      const Var &var = vars_[v];
      double value = xs[v] * var.scale;
      if (var.kind == FIT_EST_MODEL) values_[var.index] = value;
      else if (var.index != k) continue;
      else if (var.kind == FIT_EST_TIME_OFFSET) tau = value;
      else if (var.kind == FIT_EST_BASELINE_OFFSET) b0 = value;
      else b1 = value;
    }
    if (b) *b = b0;
    if (slope) *slope = b1;
    return tau;
  }

  bool Call(const std::vector<double> &xs, size_t k, double *out) {
    double tau = Fill(xs, k);
    char msg[256] = "";
    if (fit_call_model(p_, k, values_.data(), tau, out, msg, sizeof msg) == 0) return true;
    error_ = std::string(p_->traces[k].name) + ": " + (msg[0] ? msg : "the model failed");
    return false;
  }

  // The model at x, and with the baseline added.
  bool Center() {
    for (size_t k = 0; k < p_->trace_count; k++) {
      TraceCache &c = caches_[k];
      if (!Call(x, k, c.pure.data())) return false;
      double b, slope;
      Fill(x, k, &b, &slope);
      const fit_trace_rec &t = p_->traces[k];
      for (size_t i = 0; i < t.n; i++) {
        c.model[i] = c.pure[i] + fit_baseline_at(&t, b, slope, i);
        if (t.clip_at_zero && c.model[i] < 0) c.model[i] = 0;  // as the device reads it
      }
    }
    return true;
  }

  // The exact column of a baseline variable (by its scaled variable): scale for the offset, scale (x - x0)
  // for the drift.
  void BaselineColumn(const Var &var, size_t k, double *col) const {
    const fit_trace_rec &t = p_->traces[k];
    for (size_t i = 0; i < t.n; i++) col[i] = var.scale * (var.kind == FIT_EST_BASELINE_OFFSET ? 1.0 : t.x[i] - t.x[0]);
  }

  // Central (or forward) differences per trace and variable, one-sided at a bound; exact for baselines.
  bool Derivatives() {
    const bool central = final_ || p_->options.difference == FIT_DIFF_CENTRAL;
    std::vector<double> xs = x;
    for (size_t k = 0; k < p_->trace_count; k++) {
      TraceCache &c = caches_[k];
      size_t n = p_->traces[k].n;
      for (size_t j = 0; j < c.vars.size(); j++) {
        const Var &var = vars_[c.vars[j]];
        double *col = &c.jac[j * n];
        if (var.kind == FIT_EST_BASELINE_OFFSET || var.kind == FIT_EST_BASELINE_DRIFT) {
          BaselineColumn(var, k, col);
          continue;
        }
        double x0 = x[c.vars[j]], h = final_ ? var.final_step : var.step;
        double hi = std::min(x0 + h, var.upper), lo = central ? std::max(x0 - h, var.lower) : x0;
        if (!central && hi <= x0) lo = std::max(x0 - h, var.lower);  // at the upper bound: backward
        if (!(hi - lo > 1e-12 * std::max(1.0, std::fabs(x0)))) {
          error_ = std::string("the bounds of ") + Name(c.vars[j]) + " leave no room for a derivative";
          return false;
        }
        const double *fp = c.pure.data(), *fm = c.pure.data();
        if (hi != x0) {
          xs[c.vars[j]] = hi;
          if (!Call(xs, k, c.plus.data())) return Restore(xs);
          fp = c.plus.data();
        }
        if (lo != x0) {
          xs[c.vars[j]] = lo;
          if (!Call(xs, k, c.minus.data())) return Restore(xs);
          fm = c.minus.data();
        }
        xs[c.vars[j]] = x0;
        for (size_t i = 0; i < n; i++) col[i] = (fp[i] - fm[i]) / (hi - lo);
      }
      if (p_->traces[k].clip_at_zero) ClipColumns(k);
    }
    return true;
  }

  // Where the device's cut at 0 holds the model, it does not move with any variable.
  void ClipColumns(size_t k) {
    TraceCache &c = caches_[k];
    const fit_trace_rec &t = p_->traces[k];
    double b, slope;
    Fill(x, k, &b, &slope);
    for (size_t i = 0; i < t.n; i++)
      if (c.pure[i] + fit_baseline_at(&t, b, slope, i) < 0)
        for (size_t j = 0; j < c.vars.size(); j++) c.jac[j * t.n + i] = 0;
  }

  bool Restore(std::vector<double> &xs) {
    xs = x;
    return false;
  }

  std::string Name(size_t v) const {
    const Var &var = vars_[v];
    if (var.kind == FIT_EST_MODEL) return p_->params[var.index].name;
    return TraceVarName(var.kind) + "[" + std::to_string(var.index) + "]";
  }

 public:
  // "time_offset", "baseline_offset" or "baseline_drift".
  static std::string TraceVarName(fit_estimate_kind kind) {
    return kind == FIT_EST_TIME_OFFSET ? "time_offset" : kind == FIT_EST_BASELINE_OFFSET ? "baseline_offset"
                                                                                          : "baseline_drift";
  }

 private:

  fit_problem *p_;
  std::vector<Var> vars_;
  std::vector<double> values_;
  std::vector<TraceCache> caches_;
  std::vector<double> center_key_;
  std::vector<double> base_final_;  // the final steps as collected (given steps, offsets)
  bool have_center_ = false, center_ok_ = false, have_jac_ = false, jac_ok_ = false, final_ = false;
  std::string error_;
};

// Residuals w (F_i - F_model_i) of samples [begin, end) of one trace, copied from the shared cache.
class ChunkCost : public ceres::CostFunction {
 public:
  ChunkCost(const Shared *shared, const fit_trace_rec *trace, size_t k, size_t begin, size_t end)
      : shared_(shared), trace_(trace), k_(k), begin_(begin), end_(end) {
    set_num_residuals(static_cast<int>(end - begin));
    for (size_t j = 0; j < shared->cache(k).vars.size(); j++) mutable_parameter_block_sizes()->push_back(1);
  }

  bool Evaluate(double const *const *parameters, double *residuals, double **jacobians) const override {
    const TraceCache &c = shared_->cache(k_);
    if (!shared_->center_ok()) return false;
    for (size_t j = 0; j < c.vars.size(); j++)  // the cache must be of this very point
      if (parameters[j][0] != shared_->x[c.vars[j]]) return false;
    const double w = trace_->weight;
    for (size_t i = begin_; i < end_; i++) residuals[i - begin_] = w * (trace_->force[i] - c.model[i]);
    if (!jacobians) return true;
    if (!shared_->jac_ok()) return false;
    const size_t n = trace_->n;
    for (size_t j = 0; j < c.vars.size(); j++) {
      if (!jacobians[j]) continue;
      const double *col = &c.jac[j * n];
      for (size_t i = begin_; i < end_; i++) jacobians[j][i - begin_] = -w * col[i];
    }
    return true;
  }

 private:
  const Shared *shared_;
  const fit_trace_rec *trace_;
  size_t k_, begin_, end_;
};

void put(char *msg, size_t size, const std::string &text) {
  if (msg && size) std::snprintf(msg, size, "%s", text.c_str());
}

fit_stop StopOf(const ceres::Solver::Summary &s) {
  const std::string &m = s.message;
  switch (s.termination_type) {
    case ceres::CONVERGENCE:
      if (m.find("Gradient") != std::string::npos) return FIT_STOP_CONVERGED_GRADIENT;
      if (m.find("Parameter") != std::string::npos) return FIT_STOP_CONVERGED_PARAMETER;
      return FIT_STOP_CONVERGED_FUNCTION;
    case ceres::NO_CONVERGENCE: return FIT_STOP_MAX_ITERATIONS;
    case ceres::USER_SUCCESS:
    case ceres::USER_FAILURE: return FIT_STOP_USER;
    default: return FIT_STOP_FAILURE;
  }
}

// The fitted quantities of problem p, in result order: fitted model parameters, then per trace its
// time offset, baseline offset and drift (the baseline's scales: the largest |force|, and that over x's span).
std::vector<Var> CollectVars(const fit_problem *p) {
  std::vector<Var> vars;
  const double rel = p->options.relative_step, fin = p->options.covariance_step;
  const double inf = std::numeric_limits<double>::infinity();
  for (size_t j = 0; j < p->param_count; j++) {
    const fit_param_rec &r = p->params[j];
    if (!r.fitted) continue;
    double s = fit_param_scale(&r);
    vars.push_back({FIT_EST_MODEL, j, s, r.step > 0 ? r.step / s : rel, r.step > 0 ? r.step / s : fin, r.step > 0,
                    r.lower / s, r.upper / s});
  }
  for (size_t k = 0; k < p->trace_count; k++) {
    const fit_trace_rec &t = p->traces[k];
    if (t.kind == FIT_TRACE_TIME && t.fit_offset) {
      double s = fit_offset_scale(&t), h = t.offset_step / s;
      vars.push_back({FIT_EST_TIME_OFFSET, k, s, h > 0 ? h : rel, h > 0 ? h : fin, h > 0, t.offset_lower / s,
                      t.offset_upper / s});
    }
    double span = t.x[t.n - 1] - t.x[0];
    if (t.fit_baseline_offset) vars.push_back({FIT_EST_BASELINE_OFFSET, k, t.force_scale, 0, 0, true, -inf, inf});
    if (t.fit_baseline_drift) vars.push_back({FIT_EST_BASELINE_DRIFT, k, t.force_scale / span, 0, 0, true, -inf, inf});
  }
  return vars;
}

// Goodness of fit at the cached point into r (traces, samples, rms, r_squared, durbin_watson, residual_std).
void Statistics(const fit_problem *p, const Shared &sh, size_t nvars, fit_result *r) {
  double ssr_all = 0, sst_all = 0, wssr = 0, wnum = 0;
  size_t n_all = 0;
  for (size_t k = 0; k < p->trace_count; k++) {
    const fit_trace_rec &t = p->traces[k];
    double ssr, sst, num;
    fit_trace_quality(&t, sh.cache(k).model.data(), &r->traces[k], &ssr, &sst, &num);
    ssr_all += ssr;
    sst_all += sst;
    wssr += t.weight * t.weight * ssr;
    wnum += t.weight * t.weight * num;
    n_all += t.n;
  }
  r->samples = n_all;
  r->rms = std::sqrt(ssr_all / static_cast<double>(n_all));
  r->r_squared = sst_all > 0 ? 1 - ssr_all / sst_all : kNaN;
  r->durbin_watson = wssr > 0 ? wnum / wssr : kNaN;
  r->residual_std = std::sqrt(wssr / static_cast<double>(n_all - nvars));
}

// Rank of the weighted, scaled Jacobian (nvars columns, from the cache): sets r->reciprocal_condition,
// r->rank_deficient, marks the variables spanning the near-null space in `identifiable`; returns the
// number of near-null directions.
int NullSpace(const fit_problem *p, const Shared &sh, size_t nv, double tolerance, fit_result *r,
              std::vector<int> &identifiable) {
  Eigen::MatrixXd jtj = Eigen::MatrixXd::Zero(static_cast<Eigen::Index>(nv), static_cast<Eigen::Index>(nv));
  for (size_t k = 0; k < p->trace_count; k++) {
    const TraceCache &c = sh.cache(k);
    const fit_trace_rec &t = p->traces[k];
    const double w2 = t.weight * t.weight;
    for (size_t a = 0; a < c.vars.size(); a++)
      for (size_t b = 0; b <= a; b++) {
        const double *ca = &c.jac[a * t.n], *cb = &c.jac[b * t.n];
        double s = 0;
        for (size_t i = 0; i < t.n; i++) s += ca[i] * cb[i];
        jtj(static_cast<Eigen::Index>(c.vars[a]), static_cast<Eigen::Index>(c.vars[b])) += w2 * s;
      }
  }
  jtj = jtj.selfadjointView<Eigen::Lower>();
  Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eig(jtj);
  const Eigen::VectorXd &lambda = eig.eigenvalues();  // ascending
  double lmax = lambda(static_cast<Eigen::Index>(nv) - 1);
  identifiable.assign(nv, 1);
  if (!(lmax > 0)) {
    r->reciprocal_condition = 0;
    r->rank_deficient = 1;
    identifiable.assign(nv, 0);
    return static_cast<int>(nv);
  }
  r->reciprocal_condition = std::sqrt(std::max(lambda(0), 0.0) / lmax);
  int nulls = 0;
  for (Eigen::Index i = 0; i < static_cast<Eigen::Index>(nv); i++) {
    if (std::sqrt(std::max(lambda(i), 0.0) / lmax) >= tolerance) break;
    nulls++;
    for (Eigen::Index v = 0; v < static_cast<Eigen::Index>(nv); v++)
      if (std::fabs(eig.eigenvectors()(v, i)) > 0.1) identifiable[static_cast<size_t>(v)] = 0;
  }
  r->rank_deficient = nulls > 0;
  return nulls;
}

// Standard errors and correlations from ceres::Covariance into r->estimates and r->correlation.
void Covariances(ceres::Problem &problem, Shared &sh, size_t nv, int nulls, double tolerance, fit_result *r,
                 const std::vector<int> &identifiable) {
  std::vector<const double *> blocks(nv);
  for (size_t v = 0; v < nv; v++) blocks[v] = &sh.x[v];
  ceres::Covariance::Options co;
  co.algorithm_type = ceres::DENSE_SVD;
  co.null_space_rank = nulls;
  co.min_reciprocal_condition_number = 0.25 * tolerance * tolerance;  // Ceres compares sigma ratio^2
  co.num_threads = 1;
  ceres::Covariance cov(co);
  std::vector<double> c(nv * nv, kNaN);
  if (!(cov.Compute(blocks, &problem) && cov.GetCovarianceMatrix(blocks, c.data()))) std::fill(c.begin(), c.end(), kNaN);
  const double s2 = r->residual_std * r->residual_std;
  const std::vector<Var> &vars = sh.vars();
  for (size_t a = 0; a < nv; a++)
    for (size_t b = 0; b < nv; b++) c[a * nv + b] *= s2 * vars[a].scale * vars[b].scale;
  for (size_t a = 0; a < nv; a++)
    r->estimates[a].std_error = identifiable[a] && c[a * nv + a] >= 0 ? std::sqrt(c[a * nv + a]) : kNaN;
  r->correlated = 0;
  for (size_t a = 0; a < nv; a++)
    for (size_t b = 0; b < nv; b++) {
      double sa = r->estimates[a].std_error, sb = r->estimates[b].std_error;
      double rho = (a == b && std::isfinite(sa)) ? 1.0 : c[a * nv + b] / (sa * sb);
      if (!(std::isfinite(sa) && std::isfinite(sb) && sa > 0 && sb > 0)) rho = kNaN;
      r->correlation[a * nv + b] = rho;
    }
}

fit_status Allocate(const fit_problem *p, size_t nv, fit_result *r) {
  fit_result_free(r);
  r->estimates = static_cast<fit_estimate *>(std::calloc(nv, sizeof *r->estimates));
  r->correlation = static_cast<double *>(std::calloc(nv * nv, sizeof *r->correlation));
  r->values = static_cast<double *>(std::calloc(p->param_count ? p->param_count : 1, sizeof *r->values));
  r->traces = static_cast<fit_trace_stats *>(std::calloc(p->trace_count, sizeof *r->traces));
  if (!r->estimates || !r->correlation || !r->values || !r->traces) {
    fit_result_free(r);
    return FIT_ERR_NOMEM;
  }
  r->count = nv;
  r->value_count = p->param_count;
  r->trace_count = p->trace_count;
  return FIT_OK;
}

// The SI value of var in the problem (its start, or the solution once stored).
double &ProblemValue(fit_problem *p, const Var &var) {
  switch (var.kind) {
    case FIT_EST_MODEL: return p->params[var.index].value;
    case FIT_EST_TIME_OFFSET: return p->traces[var.index].offset;
    case FIT_EST_BASELINE_OFFSET: return p->traces[var.index].baseline_offset;
    default: return p->traces[var.index].baseline_drift;
  }
}

// The solver's start point and the estimates' names, units and initial values.
void StartEstimates(fit_problem *p, const std::vector<Var> &vars, Shared &sh, fit_result *r) {
  for (size_t v = 0; v < vars.size(); v++) {
    const Var &var = vars[v];
    sh.x[v] = ProblemValue(p, var) / var.scale;
    fit_estimate &e = r->estimates[v];
    e.kind = var.kind;
    if (var.kind == FIT_EST_MODEL) {
      std::snprintf(e.name, sizeof e.name, "%s", p->params[var.index].name);
      std::snprintf(e.unit, sizeof e.unit, "%s", p->params[var.index].unit);
    } else {
      std::snprintf(e.name, sizeof e.name, "%s[%zu]", Shared::TraceVarName(var.kind).c_str(), var.index);
      bool time = p->traces[var.index].kind == FIT_TRACE_TIME;
      std::snprintf(e.unit, sizeof e.unit, "%s", var.kind == FIT_EST_TIME_OFFSET ? "s"
                                                 : var.kind == FIT_EST_BASELINE_OFFSET ? "N" : time ? "N/s" : "N/m");
    }
    e.model_index = var.kind == FIT_EST_MODEL ? static_cast<int>(var.index) : -1;
    e.trace_index = var.kind == FIT_EST_MODEL ? -1 : static_cast<int>(var.index);
    e.initial = sh.Value(v);
  }
}

// The bounded variables and one residual block per trace (per sample under a robust loss).
void AddBlocks(fit_problem *p, const std::vector<Var> &vars, Shared &sh, ceres::LossFunction *loss,
               ceres::Problem &problem) {
  for (size_t v = 0; v < vars.size(); v++) {
    problem.AddParameterBlock(&sh.x[v], 1);
    if (std::isfinite(vars[v].lower)) problem.SetParameterLowerBound(&sh.x[v], 0, vars[v].lower);
    if (std::isfinite(vars[v].upper)) problem.SetParameterUpperBound(&sh.x[v], 0, vars[v].upper);
  }
  for (size_t k = 0; k < p->trace_count; k++) {
    const TraceCache &c = sh.cache(k);
    std::vector<double *> blocks;
    for (size_t v : c.vars) blocks.push_back(&sh.x[v]);
    const fit_trace_rec *t = &p->traces[k];
    size_t chunk = loss ? 1 : t->n;
    for (size_t b = 0; b < t->n; b += chunk)
      problem.AddResidualBlock(new ChunkCost(&sh, t, k, b, std::min(b + chunk, t->n)), loss, blocks);
  }
}

// Starts each fitted time offset at the best of a grid around its start: +-3 sample intervals in
// quarters (within its bounds). The cost of a time trace is rugged at the scale of a sample where its
// model jumps (a Kelvin-Voigt pad pushes d_D v at once), so a start a sample off can end in a local
// minimum that a biased damping compensates. The model parameters do not change, so a forward model
// that keeps its last run answers every point without a new one.
void AlignOffsets(fit_problem *p, const std::vector<Var> &vars, Shared &sh) {
  for (size_t v = 0; v < vars.size(); v++) {
    if (vars[v].kind != FIT_EST_TIME_OFFSET) continue;
    const size_t k = vars[v].index;
    const fit_trace_rec &t = p->traces[k];
    const double start = sh.x[v];
    double best = start, best_cost = std::numeric_limits<double>::infinity();
    for (int q = -12; q <= 12; q++) {
      double x = start + 0.25 * q;  // the offset's scale is the median sample interval
      if (x < vars[v].lower || x > vars[v].upper) continue;
      sh.x[v] = x;
      if (!sh.Evaluate(false)) continue;
      double cost = 0;
      for (size_t i = 0; i < t.n; i++) cost += (t.force[i] - sh.cache(k).model[i]) * (t.force[i] - sh.cache(k).model[i]);
      if (cost < best_cost) best_cost = cost, best = x;
    }
    sh.x[v] = best;
  }
}

// Levenberg-Marquardt with the problem's tolerances, silent, on one thread (sweeps parallelise outside).
ceres::Solver::Options SolverOptions(const fit_problem *p) {
  ceres::Solver::Options so;
  so.minimizer_type = ceres::TRUST_REGION;
  so.trust_region_strategy_type = ceres::LEVENBERG_MARQUARDT;
  so.linear_solver_type = ceres::DENSE_QR;
  so.max_num_iterations = p->options.max_iterations;
  so.function_tolerance = p->options.function_tolerance;
  so.gradient_tolerance = p->options.gradient_tolerance;
  so.parameter_tolerance = p->options.parameter_tolerance;
  so.logging_type = ceres::SILENT;
  so.minimizer_progress_to_stdout = false;
  so.num_threads = 1;
  return so;
}

// Writes the solution back into the problem and the result, marking estimates at a bound; then the
// statistics of the fit.
void StoreSolution(fit_problem *p, const std::vector<Var> &vars, Shared &sh, fit_result *r) {
  for (size_t v = 0; v < vars.size(); v++) {
    const Var &var = vars[v];
    double value = sh.Value(v);
    ProblemValue(p, var) = value;
    fit_estimate &e = r->estimates[v];
    e.value = value;
    double tol = 1e-9 * std::max(1.0, std::fabs(sh.x[v]));
    e.at_bound = sh.x[v] <= var.lower + tol ? -1 : sh.x[v] >= var.upper - tol ? 1 : 0;
  }
  for (size_t j = 0; j < p->param_count; j++) r->values[j] = p->params[j].value;
  Statistics(p, sh, vars.size(), r);
}

// Rank check, standard errors and correlations from the cached Jacobian into r.
void Uncertainty(const fit_problem *p, ceres::Problem &problem, Shared &sh, fit_result *r) {
  const size_t nv = sh.vars().size();
  std::vector<int> identifiable;
  int nulls = NullSpace(p, sh, nv, p->options.rank_tolerance, r, identifiable);
  for (size_t v = 0; v < nv; v++) r->estimates[v].identifiable = identifiable[v];
  Covariances(problem, sh, nv, nulls, p->options.rank_tolerance, r, identifiable);
  r->correlated = 0;
  for (size_t a = 0; a < nv; a++)
    for (size_t b = 0; b < nv; b++)
      if (a != b && std::fabs(r->correlation[a * nv + b]) > p->options.correlation_limit) r->correlated = 1;
}

// Each estimate's disagreement between its standard error in r and `other`, the one from the other
// Jacobian: |other / se - 1| (NaN when either is not finite), flagged above jacobian_tolerance.
void CompareJacobians(const fit_problem *p, const std::vector<double> &other, fit_result *r) {
  r->step_sensitive = 0;
  for (size_t v = 0; v < r->count; v++) {
    fit_estimate &e = r->estimates[v];
    e.jacobian_disagreement = std::fabs(other[v] / e.std_error - 1);
    if (!std::isfinite(e.std_error) && !std::isfinite(other[v])) e.jacobian_disagreement = 0;
    e.step_sensitive = !(e.jacobian_disagreement <= p->options.jacobian_tolerance);
    r->step_sensitive |= e.step_sensitive;
  }
}

// The uncertainty at the solution sh.x (Ceres left the best point there). The difference steps are chosen
// there: first relative to each estimate (covariance_step), which gives provisional standard errors; then
// each step is its parameter's standard error (within covariance_step and 10 % of the estimate), the
// scale at which the data resolve it, so that a model with small jumps in a parameter (contact events
// that move by a time step) is differenced across them instead of into one. The Jacobian at those steps
// gives the standard errors; one at steps check_step_ratio times smaller is compared with it. Returns
// false when the model fails.
bool SolutionUncertainty(const fit_problem *p, ceres::Problem &problem, Shared &sh, fit_result *r) {
  const size_t nv = sh.vars().size();
  sh.UseFinalSteps(1.0);
  if (!sh.Evaluate(true)) return false;
  Uncertainty(p, problem, sh, r);
  std::vector<double> steps(nv);
  for (size_t v = 0; v < nv; v++) {
    const Var &var = sh.vars()[v];
    double floor = var.final_step, se = r->estimates[v].std_error / var.scale;
    double ceiling = std::max(floor, 0.1 * (std::fabs(sh.x[v]) > 1e-3 ? std::fabs(sh.x[v]) : 1.0));
    steps[v] = var.own_step ? floor : std::isfinite(se) ? std::min(std::max(se, floor), ceiling) : ceiling * 0.1;
  }
  std::vector<double> fine(steps), fine_errors(nv);
  for (double &h : fine) h /= p->options.check_step_ratio;
  sh.SetFinalSteps(fine);
  if (!sh.Evaluate(true)) return false;
  Uncertainty(p, problem, sh, r);
  for (size_t v = 0; v < nv; v++) fine_errors[v] = r->estimates[v].std_error;
  sh.SetFinalSteps(steps);
  if (!sh.Evaluate(true)) return false;
  Uncertainty(p, problem, sh, r);
  CompareJacobians(p, fine_errors, r);
  return true;
}

fit_status Solve(fit_problem *p, fit_result *r, char *msg, size_t size) {
  auto started = std::chrono::steady_clock::now();
  const long calls_before = p->model_calls;
  std::vector<Var> vars = CollectVars(p);
  const size_t nv = vars.size();
  size_t n_all = 0;
  for (size_t k = 0; k < p->trace_count; k++) n_all += p->traces[k].n;
  if (p->trace_count == 0) return Fail(msg, size, FIT_ERR_INVALID, "no trace to fit");
  if (nv == 0) return Fail(msg, size, FIT_ERR_INVALID, "no parameter to fit: mark at least one as fitted");
  if (n_all <= nv)
    return Fail(msg, size, FIT_ERR_INVALID, "%zu samples cannot determine %zu parameters", n_all, nv);
  if (Allocate(p, nv, r) != FIT_OK) return Fail(msg, size, FIT_ERR_NOMEM, "out of memory");

  Shared sh(p, vars);
  StartEstimates(p, vars, sh, r);
  if (!sh.Evaluate(false)) {
    fit_result_free(r);
    return Fail(msg, size, FIT_ERR_MODEL, "the model fails at the initial values: %s", sh.error().c_str());
  }
  AlignOffsets(p, vars, sh);

  ceres::Problem::Options po;
  po.evaluation_callback = &sh;
  po.loss_function_ownership = ceres::DO_NOT_TAKE_OWNERSHIP;
  ceres::Problem problem(po);
  std::unique_ptr<ceres::LossFunction> loss;
  if (p->options.loss == FIT_LOSS_HUBER) loss = std::make_unique<ceres::HuberLoss>(p->options.loss_scale);
  if (p->options.loss == FIT_LOSS_CAUCHY) loss = std::make_unique<ceres::CauchyLoss>(p->options.loss_scale);
  AddBlocks(p, vars, sh, loss.get(), problem);

  ceres::Solver::Options so = SolverOptions(p);
  std::string why;
  if (!so.IsValid(&why)) {
    fit_result_free(r);
    return Fail(msg, size, FIT_ERR_INVALID, "solver options: %s", why.c_str());
  }
  ceres::Solver::Summary summary;
  ceres::Solve(so, &problem, &summary);
  r->iterations = summary.num_successful_steps + summary.num_unsuccessful_steps;
  r->stop = StopOf(summary);
  std::snprintf(r->stop_message, sizeof r->stop_message, "%s", summary.message.c_str());
  r->initial_cost = summary.initial_cost;
  r->final_cost = summary.final_cost;

  // the model at the solution (Ceres left the best point in sh.x; its last evaluation may be a rejected one)
  if (!sh.Evaluate(false)) {
    fit_result_free(r);
    return Fail(msg, size, FIT_ERR_SOLVER, "the model fails at the solution: %s", sh.error().c_str());
  }
  StoreSolution(p, vars, sh, r);
  if (!SolutionUncertainty(p, problem, sh, r)) {
    fit_result_free(r);
    return Fail(msg, size, FIT_ERR_SOLVER, "the model fails at the solution: %s", sh.error().c_str());
  }
  r->model_calls = p->model_calls - calls_before;
  r->seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
  return FIT_OK;
}
}  // namespace

extern "C" fit_status fit_solve(fit_problem *p, fit_result *r, char *msg, size_t size) {
  if (!p || !r) return Fail(msg, size, FIT_ERR_INVALID, "fit_solve: NULL argument");
  try {
    return Solve(p, r, msg, size);
  } catch (const std::bad_alloc &) {
    fit_result_free(r);
    put(msg, size, "out of memory while fitting");
    return FIT_ERR_NOMEM;
  } catch (const std::exception &e) {
    fit_result_free(r);
    put(msg, size, std::string("Ceres: ") + e.what());
  } catch (...) {
    fit_result_free(r);
    put(msg, size, "Ceres: unknown error while fitting");
  }
  return FIT_ERR_SOLVER;
}
