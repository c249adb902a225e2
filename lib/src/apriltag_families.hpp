#pragma once
// The AprilTag library's tag families (marker.tag_family). Internal to lib/.

#include <apriltag.h>
#include <tag16h5.h>
#include <tag25h9.h>
#include <tag36h11.h>
#include <tagStandard41h12.h>

#include "platoon/camera/mounting.hpp"

namespace platoon {

/// The family; release it with destroyAprilTagFamily.
inline apriltag_family_t* createAprilTagFamily(TagFamily f) {
  switch (f) {
    case TagFamily::tag36h11: return tag36h11_create();
    case TagFamily::tag25h9: return tag25h9_create();
    case TagFamily::tag16h5: return tag16h5_create();
    case TagFamily::tagStandard41h12: return tagStandard41h12_create();
  }
  return nullptr;
}

inline void destroyAprilTagFamily(TagFamily f, apriltag_family_t* fam) {
  switch (f) {
    case TagFamily::tag36h11: tag36h11_destroy(fam); break;
    case TagFamily::tag25h9: tag25h9_destroy(fam); break;
    case TagFamily::tag16h5: tag16h5_destroy(fam); break;
    case TagFamily::tagStandard41h12: tagStandard41h12_destroy(fam); break;
  }
}

}  // namespace platoon
