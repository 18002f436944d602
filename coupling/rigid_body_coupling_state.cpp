// RigidBodyCoupling's checkpoint: the coupling interval in progress (its
// start state and time, the wrench accumulated so far and its step count,
// the last wrenches written to bodies.csv) and the body engine's state.
#include "coupling/rigid_body_coupling.h"

namespace floatsph {
namespace {

void put_wrenches(BinaryWriter& out, const std::vector<Wrench>& w) {
  out.put<std::uint64_t>(w.size());
  for (const Wrench& x : w) out.put(x.force), out.put(x.moment);
}

void get_wrenches(BinaryReader& in, std::vector<Wrench>& w) {
  if (in.get<std::uint64_t>() != w.size())
    throw BinaryFormatError("the scene holds another number of bodies");
  for (Wrench& x : w) in.get(x.force), in.get(x.moment);
}

}  // namespace

template <int Dim>
void RigidBodyCoupling<Dim>::save_state(BinaryWriter& out) const {
  out.put<std::uint64_t>(start_.size());
  for (const BodyState& s : start_) for_each_state_field(s, [&](const auto& x) { out.put(x); });
  out.put(interval_start_);
  out.put(accumulated_dt_);
  out.put<std::int32_t>(steps_in_interval_);
  put_wrenches(out, accumulated_);
  put_wrenches(out, last_);
  put_wrenches(out, last_pairwise_);
  put_wrenches(out, last_pressure_);
  for (std::size_t b = 0; b < start_.size(); ++b)
    out.put(lagged_linear_[b]), out.put(lagged_angular_[b]);
  engine_->save_state(out);
}

template <int Dim>
void RigidBodyCoupling<Dim>::restore_state(BinaryReader& in) {
  if (in.get<std::uint64_t>() != start_.size())
    throw BinaryFormatError("the scene holds another number of bodies");
  for (BodyState& s : start_) for_each_state_field(s, [&](auto& x) { in.get(x); });
  in.get(interval_start_);
  in.get(accumulated_dt_);
  steps_in_interval_ = in.get<std::int32_t>();
  get_wrenches(in, accumulated_);
  get_wrenches(in, last_);
  get_wrenches(in, last_pairwise_);
  get_wrenches(in, last_pressure_);
  for (std::size_t b = 0; b < start_.size(); ++b)
    in.get(lagged_linear_[b]), in.get(lagged_angular_[b]);
  engine_->restore_state(in);
}

template void RigidBodyCoupling<2>::save_state(BinaryWriter&) const;
template void RigidBodyCoupling<3>::save_state(BinaryWriter&) const;
template void RigidBodyCoupling<2>::restore_state(BinaryReader&);
template void RigidBodyCoupling<3>::restore_state(BinaryReader&);

}  // namespace floatsph
