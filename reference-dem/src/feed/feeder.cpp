// Feeding: one disc every T, released at rest H above the top.
#include "feed/feeder.hpp"

#include <algorithm>

namespace sandpile::dem {

double Feeder::class_diameter(int c) const
{
  const double width = (params_.d_max - params_.d_min) / params_.classes;
  return params_.d_min + (c + 0.5) * width;
}

FedDisc Feeder::next(double y_top)
{
  FedDisc disc{};
  const double u_diameter = random_.uniform();
  if (params_.diameters == DiameterDistribution::classes) {
    int c = std::min(params_.classes - 1, static_cast<int>(u_diameter * params_.classes));
    disc.diameter = class_diameter(c);
    disc.type = 2 + c;
  } else {
    disc.diameter = params_.d_min + (params_.d_max - params_.d_min) * u_diameter;
    disc.type = 2;
  }
  const double u_offset = random_.uniform();
  disc.x = params_.release_x + params_.release_jitter * (2.0 * u_offset - 1.0);
  disc.y = y_top + params_.drop_height;
  return disc;
}

} // namespace sandpile::dem
