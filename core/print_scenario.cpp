#include "core/print_scenario.hpp"

#include <cmath>
#include <limits>
#include <numbers>

#include "core/errors.hpp"
#include "core/field_setup.hpp"
#include "core/geometry.hpp"
#include "core/rng.hpp"

namespace tonerdem {
namespace {

double drum_bottom(const Config& c, double x) {  // y of the drum surface above x
  const double R = c.rollers.drum_radius;
  return c.rollers.gap + R - std::sqrt(R * R - x * x);
}

}  // namespace

PrintPlan plan_print(const Config& c) {
  const PrintConfig& pr = c.print;
  PrintPlan p;
  p.drum_speed = c.rollers.drum_surface_speed;
  if (!(p.drum_speed > 0.0)) throw InputError("rollers.drum_surface_speed must be > 0 to print");
  p.line_length = static_cast<double>(pr.line_pixels) * 25.4e-3 / pr.resolution_dpi;
  p.track_on = pr.line_start;
  p.track_off = pr.line_start + p.line_length / p.drum_speed;
  p.record_x = pr.record_x;
  // The drum point at x = 0 at t_off reaches the recorder after record_x / v_d; then the tail.
  const double margin = 0.5 * p.line_length;
  if (p.drum_speed * p.track_on < margin)
    throw InputError(
        "print.line_start must be at least half the line's travel time, so the curve "
        "starts on drum that passed the nip after t = 0");
  p.duration = p.track_off + (margin + p.record_x) / p.drum_speed + pr.tail;
  p.curve_x0 = p.drum_speed * p.track_on - margin;
  p.curve_bins =
      static_cast<std::size_t>(std::ceil((p.line_length + 2 * margin) / pr.coverage_bin));
  return p;
}

DrumInflow::DrumInflow(const Config& c, std::uint64_t member) : c_(c), member_(member) {
  const double r_max = c.toner.radius_mean * (1.0 + c.toner.radius_spread);
  slab_ = 4.0 * r_max * (1.0 + 2.0 * c.toner.centre_distance_ratio);
  x_in_ = -0.5 * c.domain.width;
}

std::uint64_t DrumInflow::slabs_due(double t) const {
  return static_cast<std::uint64_t>(std::floor(t * c_.rollers.drum_surface_speed / slab_));
}

void DrumInflow::add_slab(ParticleStore& p) {
  fill(p, x_in_, x_in_ + slab_);
  ++slabs_;
}

void DrumInflow::fill(ParticleStore& p, double x_lo, double x_hi) {
  const TonerConfig& t = c_.toner;
  const ClusterTemplate shape = ClusterTemplate::from_config(t.cluster, t.centre_distance_ratio);
  double extent = 1.0;
  for (std::size_t k = 0; k < shape.size(); ++k)
    extent = std::fmax(extent, 1.0 + std::hypot(shape.offset_x[k], shape.offset_y[k]));
  const double r_min = t.radius_mean * (1.0 - t.radius_spread),
               r_max = t.radius_mean * (1.0 + t.radius_spread);
  const double thickness = c_.print.inflow_thickness;
  // Existing spheres that a new particle could touch.
  struct Disc {
    double x, y, r;
  };
  std::vector<Disc> near;
  for (std::size_t s = 0; s < p.sphere_total(); ++s)
    if (p.sx[s] > x_lo - 2 * extent * r_max && p.sx[s] < x_hi + 2 * extent * r_max)
      near.push_back({p.sx[s], p.sy[s], p.radius[s]});
  const double area = shape.size() * std::numbers::pi * t.radius_mean * t.radius_mean;
  const auto count =
      static_cast<long>(std::lround(c_.print.inflow_packing * (x_hi - x_lo) * thickness / area));
  const double omega_d = c_.rollers.drum_surface_speed / c_.rollers.drum_radius;
  const double cy = c_.rollers.gap + c_.rollers.drum_radius;
  CounterRng rng(c_.simulation.seed, (member_ << 32) ^ streams_++, RngPurpose::placement);
  std::vector<double> xs(shape.size()), ys(shape.size());
  for (long placed = 0, attempts = 0; placed < count && attempts < 200 * count; ++attempts) {
    const double r = rng.uniform(r_min, r_max), angle = rng.uniform(0.0, 2.0 * std::numbers::pi);
    const double x = rng.uniform(x_lo, x_hi);
    const double top = drum_bottom(c_, x) - extent * r,
                 bottom = drum_bottom(c_, x) - thickness + extent * r;
    if (top <= bottom)
      throw InputError("print.inflow_thickness is thinner than one toner particle");
    const double y = rng.uniform(bottom, top);
    const double co = std::cos(angle), si = std::sin(angle);
    bool free = true;
    for (std::size_t k = 0; k < shape.size() && free; ++k) {
      xs[k] = x + r * (co * shape.offset_x[k] - si * shape.offset_y[k]);
      ys[k] = y + r * (si * shape.offset_x[k] + co * shape.offset_y[k]);
      if (gap_to_cylinder(xs[k], ys[k], r, 0.0, cy, c_.rollers.drum_radius) < 0.0) free = false;
      for (const Disc& d : near)
        if (std::hypot(d.x - xs[k], d.y - ys[k]) < d.r + r) free = false;
    }
    if (!free) continue;
    for (std::size_t k = 0; k < shape.size(); ++k) near.push_back({xs[k], ys[k], r});
    const std::size_t b =
        static_cast<std::size_t>(p.add_body(shape, r, t.density, toner, x, y, angle));
    p.vx[b] = -omega_d * (y - cy);  // moving with the drum surface: omega z x (x - c)
    p.vy[b] = omega_d * x;
    p.omega[b] = omega_d;
    ++placed;
    ++particles_;
  }
}

CoverageRecorder::CoverageRecorder(const Config& c, const PrintPlan& plan)
    : x_rec_(plan.record_x),
      v_d_(plan.drum_speed),
      drum_cy_(c.rollers.gap + c.rollers.drum_radius),
      drum_r_(c.rollers.drum_radius),
      on_gap_(c.print.on_drum_gap) {}

void CoverageRecorder::observe(const ParticleStore& p, double t) {
  for (std::size_t i = 0; i < p.body_count(); ++i) {
    const std::uint32_t id = p.body_id[i];
    if (id >= prev_x_.size()) prev_x_.resize(id + 1, std::numeric_limits<double>::quiet_NaN());
    const double prev = prev_x_[id], x = p.x[i];
    prev_x_[id] = x;
    if (!(prev < x_rec_ && x >= x_rec_)) continue;
    double gap = std::numeric_limits<double>::infinity(), lo = x, hi = x;
    for (std::uint32_t s = p.first_sphere[i]; s < p.first_sphere[i] + p.sphere_count[i]; ++s) {
      gap = std::fmin(gap, gap_to_cylinder(p.sx[s], p.sy[s], p.radius[s], 0.0, drum_cy_, drum_r_));
      lo = std::fmin(lo, p.sx[s] - p.radius[s]);
      hi = std::fmax(hi, p.sx[s] + p.radius[s]);
    }
    if (gap < on_gap_) footprints_.push_back({v_d_ * t - hi, v_d_ * t - lo});  // p = v_d t - x
  }
}

Scenario build_print_scenario(const Config& c, const PrintPlan& plan, DrumInflow& inflow) {
  Scenario s;
  s.setup = nip_setup(c);
  if (s.setup.fields) {
    s.setup.fields->track_on = plan.track_on;
    s.setup.fields->track_off = plan.track_off;
  }
  // The drum carries its layer up to the nip: downstream of it the drum at t = 0 would hold toner
  // that never passed the nip (a start-up artefact on the coverage curve).
  inflow.fill(s.particles, -0.5 * c.domain.width, 0.0);
  return s;
}

}  // namespace tonerdem
