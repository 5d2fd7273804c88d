#include "core/inflow.hpp"

#include <cmath>
#include <limits>
#include <numbers>
#include <optional>
#include <sstream>
#include <vector>

#include "core/errors.hpp"
#include "core/geometry.hpp"

namespace tonerdem {

LayerInflow::LayerInflow(const Config& c, InflowSurface surface, std::uint64_t member)
    : c_(c), member_(member) {
  const RollersConfig& r = c.rollers;
  if (surface == InflowSurface::drum) {  // as in nip_setup: centre above, turning +x at the nip
    cy_ = r.gap + r.drum_radius;
    radius_ = r.drum_radius;
    speed_ = r.drum_surface_speed;
    omega_ = speed_ / radius_;
    side_ = -1.0;
    thickness_ = c.print.inflow_thickness;
    packing_ = c.print.inflow_packing;
    purpose_ = RngPurpose::placement;
    opposite_cy_ = -r.imaging_radius;
    opposite_radius_ = r.imaging_radius;
    reserved_ = 0.0;  // the drum's layer is placed first
  } else {
    cy_ = -r.imaging_radius;
    radius_ = r.imaging_radius;
    speed_ = r.imaging_surface_speed;
    omega_ = -speed_ / radius_;
    side_ = 1.0;
    thickness_ = c.print.roller_inflow_thickness;
    packing_ = c.print.roller_inflow_packing;
    purpose_ = RngPurpose::roller_placement;
    opposite_cy_ = r.gap + r.drum_radius;
    opposite_radius_ = r.drum_radius;
    reserved_ = c.print.inflow_thickness;
  }
  const double r_max = c.toner.radius_mean * (1.0 + c.toner.radius_spread);
  slab_ = 4.0 * r_max * (1.0 + 2.0 * c.toner.centre_distance_ratio);
  // The layer enters at the window's upstream edge: -x for a surface moving +x at the nip.
  x_in_ = speed_ >= 0.0 ? -0.5 * c.domain.width : 0.5 * c.domain.width;
}

void LayerInflow::fill_to_nip(ParticleStore& p) {
  if (x_in_ < 0.0)
    fill(p, x_in_, 0.0);
  else
    fill(p, 0.0, x_in_);
}

void LayerInflow::fill_window(ParticleStore& p) {
  if (!active()) return;
  const double half = 0.5 * c_.domain.width;
  const auto n = static_cast<std::uint64_t>(std::ceil(c_.domain.width / slab_));
  for (std::uint64_t k = n; k-- > 0;) {  // slab k lies k slabs downstream of the upstream edge
    const double near_edge = static_cast<double>(k) * slab_, far_edge = near_edge + slab_;
    if (x_in_ < 0.0)
      fill(p, -half + near_edge, std::fmin(-half + far_edge, half));
    else
      fill(p, std::fmax(half - far_edge, -half), half - near_edge);
  }
}

double LayerInflow::surface_y(double x) const {
  return cy_ + side_ * std::sqrt(radius_ * radius_ - x * x);
}

double LayerInflow::room(double x) const {
  // The opposite surface faces this one: its near side is -side_ from its centre.
  const double opposite_y =
      opposite_cy_ - side_ * std::sqrt(opposite_radius_ * opposite_radius_ - x * x);
  return std::fmin(thickness_, side_ * (opposite_y - surface_y(x)) - reserved_);
}

std::uint64_t LayerInflow::slabs_due(double t) const {
  if (!active()) return 0;
  return static_cast<std::uint64_t>(std::floor(t * std::fabs(speed_) / slab_));
}

void LayerInflow::add_slab(ParticleStore& p) {
  if (x_in_ < 0.0)
    fill(p, x_in_, x_in_ + slab_);
  else
    fill(p, x_in_ - slab_, x_in_);
  ++slabs_;
}

void LayerInflow::fill(ParticleStore& p, double x_lo, double x_hi) {
  if (!active()) return;
  const TonerConfig& t = c_.toner;
  const ClusterTemplate shape = ClusterTemplate::from_config(t.cluster, t.centre_distance_ratio);
  double extent = 1.0;
  for (std::size_t k = 0; k < shape.size(); ++k)
    extent = std::fmax(extent, 1.0 + std::hypot(shape.offset_x[k], shape.offset_y[k]));
  const double r_min = t.radius_mean * (1.0 - t.radius_spread),
               r_max = t.radius_mean * (1.0 + t.radius_spread);
  if (thickness_ < 2.0 * extent * r_max) {
    std::ostringstream m;
    m << "print." << (side_ < 0 ? "" : "roller_") << "inflow_thickness = " << thickness_
      << " m is thinner than the largest toner particle (" << 2.0 * extent * r_max
      << " m across): the layer holds whole particles";
    throw InputError(m.str());
  }
  std::vector<Disc> near;  // existing spheres a new particle could land on
  for (std::size_t s = 0; s < p.sphere_total(); ++s)
    if (p.sx[s] > x_lo - 2 * extent * r_max && p.sx[s] < x_hi + 2 * extent * r_max)
      near.push_back({p.sx[s], p.sy[s], p.radius[s]});
  const double area =
      static_cast<double>(shape.size()) * std::numbers::pi * t.radius_mean * t.radius_mean;
  const auto count = static_cast<long>(std::lround(packing_ * (x_hi - x_lo) * thickness_ / area));
  CounterRng rng(c_.simulation.seed, (member_ << 32) ^ streams_++, purpose_);
  std::vector<double> ox(shape.size()), oy(shape.size());
  for (long placed = 0, attempts = 0; placed < count && attempts < 20 * count; ++attempts) {
    const double r = rng.uniform(r_min, r_max), angle = rng.uniform(0.0, 2.0 * std::numbers::pi);
    const double x = rng.uniform(x_lo, x_hi);
    const double co = std::cos(angle), si = std::sin(angle);
    for (std::size_t k = 0; k < shape.size(); ++k) {
      ox[k] = r * (co * shape.offset_x[k] - si * shape.offset_y[k]);
      oy[k] = r * (si * shape.offset_x[k] + co * shape.offset_y[k]);
    }
    const double room_x = room(x);
    if (room_x < 2.0 * extent * r) continue;  // the nip leaves no room for this particle here
    const std::optional<double> y = deposit(x, ox, oy, r, room_x - extent * r, near);
    if (!y) continue;
    for (std::size_t k = 0; k < shape.size(); ++k) near.push_back({x + ox[k], *y + oy[k], r});
    const auto b = static_cast<std::size_t>(p.add_body(shape, r, t.density, toner, x, *y, angle));
    p.vx[b] = -omega_ * (y.value() - cy_);  // moving with the surface: omega z x (x - c)
    p.vy[b] = omega_ * x;
    p.omega[b] = omega_;
    ++placed;
    ++particles_;
  }
}

std::optional<double> LayerInflow::deposit(double x, const std::vector<double>& ox,
                                           const std::vector<double>& oy, double r, double start,
                                           const std::vector<Disc>& near) const {
  // The body's centre starts `start` out from the surface and moves towards it (direction u
  // along y) by s until its first sphere touches the surface or a sphere already there.
  const double u = -side_, y0 = surface_y(x) + side_ * start;
  double s_stop = std::numeric_limits<double>::infinity();
  for (std::size_t k = 0; k < ox.size(); ++k) {
    const double xk = x + ox[k], yk = y0 + oy[k];
    const double reach = radius_ + r;  // the surface: |(xk, y) - (0, cy)| = R + r, near side
    s_stop = std::fmin(s_stop, u * (cy_ - u * std::sqrt(reach * reach - xk * xk) - yk));
    for (const Disc& d : near) {
      const double dx = d.x - xk, contact = d.r + r;
      if (std::fabs(dx) >= contact) continue;
      const double half = std::sqrt(contact * contact - dx * dx);
      const double s_first = u * (d.y - u * half - yk), s_last = u * (d.y + u * half - yk);
      if (s_last <= 0.0) continue;             // behind the path
      if (s_first < 0.0) return std::nullopt;  // overlaps at the start: the layer is full here
      s_stop = std::fmin(s_stop, s_first);
    }
  }
  if (!(s_stop >= 0.0)) return std::nullopt;
  return y0 + u * s_stop;
}

}  // namespace tonerdem
