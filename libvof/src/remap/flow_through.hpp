// Material passing through an element within one remap step. The volume of
// a material leaving a donor is bounded by what the donor has of it in the
// step, its holding on x- plus its inflow (material_transport.hpp), not by
// the holding alone (a diagonal translation moves material through the
// corner neighbour). The part of the outflow beyond the holding is material
// that entered the donor in this step: it carries the mean state of the
// donor's inflow (weight per volume: the density; value: the weighted mean),
// not the donor's own state, so that what remains in the donor is a convex
// combination of what it held and what entered (no extrapolation, no
// negative weight).
#pragma once

#include <cstddef>
#include <cstdint>
#include <span>

namespace vof {

/// One flux of a field: `volume` (> 0) moved from donor to receiver (either
/// may be -1, outside the domain), `density` the donor's weight per volume
/// (1 for per-volume weights); its weight and values are at index `flux` of
/// the arrays of add_through_flows.
struct FlowLink {
  std::int64_t donor;
  std::int64_t receiver;
  double volume;
  double density;
  std::size_t flux;
};

/// A flow-through donor: element and the part t in (0, 1) of its outflow
/// that passes through it.
struct ThroughDonor {
  std::int64_t element;
  double part;
};

/// The part (O - H) / O of an outflow O beyond the holding H, 0 if O <= H.
inline double through_part(double outflow, double holding) noexcept {
  return outflow > holding ? (outflow - holding) / outflow : 0.0;
}

/// Completes the fluxes of the flow-through donors (sorted by element);
/// `links` must contain every flux entering or leaving one of them (each
/// once). On input weights[j] and values[j * nc + c] (j = the link's flux)
/// are the held part of the flux: weight (1 - t_d) V_j rho_d and the donor's
/// value; fluxes from other donors are complete. A flux leaving a
/// flow-through donor d gets the through part t_d V_j, of weight
/// t_d V_j rho_in and value u_in, where rho_in is d's inflow weight per
/// inflow volume (1 for per-volume weights) and u_in the weight-mean of its
/// inflow values. Since that inflow may itself come from a flow-through
/// donor, Gauss-Seidel sweeps over the donors run until the fluxes stop
/// changing, at most max_through_sweeps (then the last fluxes are used,
/// sender and receiver using the same flux; an element that held none of
/// the material then keeps its inflow mean, which differs from what it sent
/// by the sweeps' residual). Corner transport makes chains and cycles of
/// such donors common (material passing a corner, sent on by an element
/// that held none of it): 8 sweeps left 2e-11 of a material field's
/// quantity unconserved on perturbed triangles, 64 leave round-off. Where
/// nothing flows in (round-off), the donor's own density and value are used.
constexpr int max_through_sweeps = 64;
void add_through_flows(std::span<const ThroughDonor> donors, std::span<const FlowLink> links, std::size_t nc,
                       bool per_volume, std::span<double> weights, std::span<double> values);

}  // namespace vof
