#pragma once
// The AprilTag library's tag families by our names (marker.tag_family). Internal to lib/.

#include <apriltag.h>
#include <tag16h5.h>
#include <tag25h9.h>
#include <tag36h11.h>
#include <tagStandard41h12.h>

#include <string>

namespace platoon {

/// The family, or null for a name we do not know; release it with destroyAprilTagFamily.
inline apriltag_family_t* createAprilTagFamily(const std::string& f) {
  if (f == "36h11") return tag36h11_create();
  if (f == "25h9") return tag25h9_create();
  if (f == "16h5") return tag16h5_create();
  if (f == "standard41h12") return tagStandard41h12_create();
  return nullptr;
}

inline void destroyAprilTagFamily(const std::string& f, apriltag_family_t* fam) {
  if (f == "36h11") tag36h11_destroy(fam);
  else if (f == "25h9") tag25h9_destroy(fam);
  else if (f == "16h5") tag16h5_destroy(fam);
  else if (f == "standard41h12") tagStandard41h12_destroy(fam);
}

}  // namespace platoon
