#include "core/observers.hpp"

#include <cstdio>

namespace tonerdem {

DiagnosticsRecorder::DiagnosticsRecorder(io::Hdf5File& file)
    : series_(file, "/timeseries",
              {"time", "kinetic_energy", "elastic_energy", "bodies", "pair_contacts",
               "boundary_contacts", "max_overlap"}) {}

void DiagnosticsRecorder::record(const Simulation& sim) {
  const Diagnostics d = sim.diagnostics();
  const double row[] = {d.time,
                        d.kinetic_energy,
                        d.elastic_energy,
                        static_cast<double>(d.bodies),
                        static_cast<double>(d.pair_contacts),
                        static_cast<double>(d.boundary_contacts),
                        d.max_overlap};
  series_.append(row);
}

void SnapshotRecorder::record(const Simulation& sim) {
  const ParticleStore& p = sim.particles();
  char group[32];
  std::snprintf(group, sizeof group, "/snapshots/%06zu", snapshots_.size());
  const std::size_t n = p.sphere_total();
  std::vector<double> pos(3 * n, 0.0), vel(3 * n, 0.0), charge(n);
  std::vector<std::uint32_t> body_id(n);
  for (std::size_t i = 0; i < n; ++i) {
    pos[3 * i] = p.sx[i];
    pos[3 * i + 1] = p.sy[i];
    vel[3 * i] = p.svx[i];
    vel[3 * i + 1] = p.svy[i];
    body_id[i] = p.body_id[p.owner[i]];
    charge[i] = p.carries_field_columns() ? p.charge[p.owner[i]] : 0.0;
  }
  const std::string g = group;
  file_.write_matrix(g + "/position", pos, n, 3);
  file_.write_matrix(g + "/velocity", vel, n, 3);
  file_.write(g + "/radius", p.radius);
  file_.write(g + "/angular_velocity", p.somega);
  file_.write(g + "/sphere_id", p.sphere_id);
  file_.write(g + "/body_id", body_id);
  file_.write(g + "/charge", charge);
  file_.set_attribute(g, "time", sim.time());
  file_.set_attribute(g, "step", static_cast<std::int64_t>(sim.step_count()));
  snapshots_.push_back({sim.time(),
                        g,
                        n,
                        {"radius", "angular_velocity", "sphere_id", "body_id", "charge"},
                        {"velocity"},
                        {io::XdmfNumber::Float64, io::XdmfNumber::Float64, io::XdmfNumber::UInt32,
                         io::XdmfNumber::UInt32, io::XdmfNumber::Float64}});
}

void SnapshotRecorder::write_xdmf(const std::string& xmf_path, const std::string& h5_name) const {
  io::write_particle_xdmf(xmf_path, h5_name, snapshots_);
}

}  // namespace tonerdem
