#pragma once
// Results to pictures (core/plot/charts.hpp): the ensemble's coverage profile with its fits and
// a snapshot of the nip coloured by charge.
#include <string>
#include <vector>

#include "core/analysis/sigmoid_fit.hpp"
#include "core/config.hpp"
#include "core/particle_store.hpp"

namespace tonerdem {

/// The averaged coverage (and the members' curves, faintly) with both sigmoid fits and their
/// 10%/90% marks.
void write_coverage_png(const std::string& png, const std::vector<analysis::CoverageCurve>& members,
                        const analysis::CoverageCurve& average, const analysis::LineFit& fit);

/// The nip window with the toner spheres coloured by their particle's charge [fC].
void write_nip_snapshot_png(const std::string& png, const ParticleStore& p, const Config& c,
                            const std::string& title);

}  // namespace tonerdem
