// The Verlet list's part of a checkpoint: the pairs with their history and the reference
// positions and limits of the rebuild rule (write_state/read_state), and the counters of a run
// (write_run/read_run), so that a resumed run goes on bit for bit.
#include "neighbor/verlet_list.hpp"

#include <limits>
#include <utility>

namespace sandpile::dem {

void VerletList::write_state(BinaryWriter &w) const
{
  w.put(first_), w.put(second_), w.put(reduced_mass_);
  w.put(h0_), w.put(h1_);
  w.put(std::vector<std::uint8_t>(touching_.begin(), touching_.end())); // 0 or 1
  w.put(x_ref_), w.put(y_ref_), w.put(limit_sq_);
}

void VerletList::read_state(BinaryReader &r, const Discs &d)
{
  std::vector<std::uint32_t> first, second;
  std::vector<double> reduced_mass, h0, h1;
  std::vector<std::uint8_t> touching;
  std::vector<double> x_ref, y_ref, limit_sq;
  r.get(first), r.get(second), r.get(reduced_mass);
  r.get(h0), r.get(h1), r.get(touching);
  r.get(x_ref), r.get(y_ref), r.get(limit_sq);
  for (std::uint8_t t : touching)
    if (t > 1) r.fail("pair contact flag is not 0 or 1");
  const std::size_t np = first.size();
  for (std::size_t s : {second.size(), reduced_mass.size(), h0.size(), h1.size(), touching.size()})
    if (s != np) r.fail("pair arrays of unequal length");
  if (x_ref.size() != y_ref.size() || limit_sq.size() != x_ref.size())
    r.fail("reference positions of unequal length");
  // The pairs index the discs as they were at the build (x_ref holds their positions): after a
  // removal and before the rebuild, that is more discs than there are now.
  const std::size_t n_build = x_ref.size();
  for (std::size_t p = 0; p < np; ++p)
    if (first[p] >= n_build || second[p] >= n_build) r.fail("pair index out of range");
  const double any = std::numeric_limits<double>::max();
  const double tiny = std::numeric_limits<double>::min();
  constexpr double max_coordinate = 1e300;
  r.check_range(reduced_mass, "pair", "reduced_mass", tiny, any);
  r.check_range(h0, "pair", "history h0", -any, any);
  r.check_range(h1, "pair", "history h1", -any, any);
  r.check_range(x_ref, "disc", "x at the list build", -max_coordinate, max_coordinate);
  r.check_range(y_ref, "disc", "y at the list build", -max_coordinate, max_coordinate);
  r.check_range(limit_sq, "disc", "displacement limit", 0.0, any);

  ++generation_;
  first_.assign(first.begin(), first.end());
  second_.assign(second.begin(), second.end());
  reduced_mass_.assign(reduced_mass.begin(), reduced_mass.end());
  h0_.assign(h0.begin(), h0.end());
  h1_.assign(h1.begin(), h1.end());
  touching_.assign(touching.begin(), touching.end());
  x_ref_ = std::move(x_ref);
  y_ref_ = std::move(y_ref);
  limit_sq_ = std::move(limit_sq);
  // the radii as build() copies them; a list waiting for its rebuild after a removal indexes
  // discs that have moved or gone, and its radii are not read before the rebuild replaces them
  const std::size_t n = d.size();
  radius_i_.resize(first_.size());
  radius_j_.resize(first_.size());
  for (std::size_t p = 0; p < first_.size(); ++p) {
    radius_i_[p] = first_[p] < n ? d.radius[first_[p]] : 0.0;
    radius_j_[p] = second_[p] < n ? d.radius[second_[p]] : 0.0;
  }
  // the local rule's cells and partners, as the build made them (from the build positions); a
  // list waiting for its rebuild (other discs than at the build) needs none
  if (rule_ == RebuildRule::local && n == x_ref_.size() && n > 0) {
    bin_discs(d, x_ref_, y_ref_);
    list_partners(n);
  }
}

void VerletList::write_run(BinaryWriter &w) const
{
  w.put<std::int64_t>(builds_);
}

void VerletList::read_run(BinaryReader &r)
{
  builds_ = r.get<std::int64_t>();
}

void VerletList::start_from(const Discs &d, const BinaryReader &r)
{
  for (std::size_t p = 0; p < first_.size(); ++p)
    if (first_[p] >= d.size() || second_[p] >= d.size()) r.fail("pair index out of range");
  if (x_ref_.size() != d.size()) x_ref_ = d.x;
  if (y_ref_.size() != d.size()) y_ref_ = d.y;
}

} // namespace sandpile::dem
