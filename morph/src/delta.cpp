// DeltaMorph and Stepper: the seed's optimisation (precomputed b - a, then one add per float per
// frame). Fast, but neither is exact: fl(b - a) is rounded, and each addition rounds again, so
// the stepped frames drift from the direct morph by up to about k/2 ulp after k steps
// (morph/README.md, "Stepping drift"). Never used for reference images.
#include "kernels.hpp"

namespace mmm::morph {
namespace {

/// Writes `flat` (laid out as flatten_attributes) back into the attribute arrays of `out`,
/// which already have the right sizes.
void unflatten(std::span<const float> flat, Frame& out) {
    std::size_t offset = 0;
    for (std::span<float> part : {detail::floats_of(out.positions), detail::floats_of(out.normals),
                                  detail::floats_of(out.texcoords), detail::floats_of(out.colors)}) {
        std::copy_n(flat.data() + offset, part.size(), part.data());
        offset += part.size();
    }
}

void shape_like(const Frame& model, Frame& out) {
    out.indices = model.indices;
    out.positions.resize(model.positions.size());
    out.normals.resize(model.normals.size());
    out.texcoords.resize(model.texcoords.size());
    out.colors.resize(model.colors.size());
}

}  // namespace

DeltaMorph::DeltaMorph(const Frame& a, const Frame& b) : base(a) {
    const std::vector<float> from = flatten_attributes(a), to = flatten_attributes(b);
    delta.resize(from.size());
    for (std::size_t i = 0; i < from.size(); ++i) delta[i] = to[i] - from[i];
}

void DeltaMorph::evaluate(float t, Frame& out) const {
    const std::vector<float> from = flatten_attributes(base);
    std::vector<float> flat(from.size());
    for (std::size_t i = 0; i < from.size(); ++i) flat[i] = from[i] + delta[i] * t;
    shape_like(base, out);
    unflatten(flat, out);
    renormalize(out.normals);
}

Stepper::Stepper(const DeltaMorph& deltas, int steps)
    : deltas_(&deltas), state_(flatten_attributes(deltas.base)), current_(deltas.base), steps_(std::max(steps, 1)) {
    const auto divisor = static_cast<float>(steps_);
    increment_.resize(deltas.delta.size());
    for (std::size_t i = 0; i < increment_.size(); ++i) increment_[i] = deltas.delta[i] / divisor;
}

void Stepper::step() {
    for (std::size_t i = 0; i < state_.size(); ++i) state_[i] += increment_[i];
    ++index_;
    publish();
}

void Stepper::publish() {
    shape_like(deltas_->base, current_);
    unflatten(state_, current_);
    renormalize(current_.normals);
}

}  // namespace mmm::morph
