#pragma once
// Results to pictures (core/plot/charts.hpp): the ensemble's coverage profile with its fits and
// a snapshot of the nip coloured by charge.
#include <string>
#include <vector>

#include "core/analysis/sigmoid_fit.hpp"
#include "core/config.hpp"
#include "core/force_map.hpp"
#include "core/particle_store.hpp"
#include "core/plot/charts.hpp"

namespace tonerdem {

/// The averaged coverage (and the members' curves, faintly) with both sigmoid fits over the data,
/// unscaled, and their 10%/90% marks at 10% and 90% of each fit's own plateau.
plot::CoverageFigure coverage_figure(const std::vector<analysis::CoverageCurve>& members,
                                     const analysis::CoverageCurve& average,
                                     const analysis::LineFit& fit);
void write_coverage_png(const std::string& png, const std::vector<analysis::CoverageCurve>& members,
                        const analysis::CoverageCurve& average, const analysis::LineFit& fit);

/// The toner spheres in x in [x_lo, x_hi] (default: the nip, +-5 gaps) coloured by their
/// particle's charge [fC].
struct SnapshotView {
  double x_lo = 0.0, x_hi = 0.0;  ///< [m]; equal: the nip
};
void write_nip_snapshot_png(const std::string& png, const ParticleStore& p, const Config& c,
                            const std::string& title, const SnapshotView& view = {});

/// One panel of a force map (`values`: m.on or m.off) in x in [x_lo, x_hi] (default: the nip,
/// +-5 gaps, as the snapshot) as a heat map, red where the test particle is pulled to the drum and
/// blue to the roller, grey outside the gap, with the zero contour. The colour is the signed log
/// sign(F) log10(1 + |F| / 0.1 nN), each panel scaled to its largest |value|: the electric force
/// near the drum (~1e-6 N) and the magnet's (~1e-9 N) differ by three decades.
void write_force_map_png(const std::string& png, const ForceMap& m,
                         const std::vector<double>& values, const Config& c,
                         const std::string& title, const SnapshotView& view = {});

}  // namespace tonerdem
