#pragma once
// A picture of the bed (sim/bed_picture.h) as the dashboard's job page draws it, lengths in mm
// and temperatures in K, one entry per sphere (a value that is not finite is null):
//
//   {"time_s": t, "width_mm": W, "height_mm": H,
//    "x": […], "z": […], "r": […], "t": […], "size": […]}   size: spheres in its body

#include <string>

#include "hotbed/sim/bed_picture.h"

namespace hotbed::server {

std::string bed_picture_json(const sim::BedPicture& picture);

}  // namespace hotbed::server
