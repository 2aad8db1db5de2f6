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
    for (std::span<float> part : detail::attribute_floats(out)) {
        std::copy_n(flat.data() + offset, part.size(), part.data());
        offset += part.size();
    }
}

/// out[i] = from[i] + delta[i] · t in float: two roundings (the product, the sum).
void add_scaled(const float* from, const float* delta, float t, float* out, std::size_t n) {
    for (std::size_t i = 0; i < n; ++i) out[i] = from[i] + delta[i] * t;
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
    shape_like(base, out);
    const auto from = detail::attribute_floats(base);
    const auto to = detail::attribute_floats(out);
    std::size_t offset = 0;  // where this attribute's deltas start in `delta`
    for (std::size_t part = 0; part < from.size(); ++part) {
        add_scaled(from[part].data(), delta.data() + offset, t, to[part].data(), from[part].size());
        offset += from[part].size();
    }
    renormalize(out.normals);
}

Stepper::Stepper(const DeltaMorph& deltas, int steps)
    : deltas_(&deltas),
      state_(flatten_attributes(deltas.base)),
      current_(deltas.base),
      steps_(std::max(steps, 1)) {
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
