#include "platoon/render/textures.hpp"

#include <common/image_u8.h>
#include <visp3/io/vpImageIo.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <mutex>

#include "../apriltag_families.hpp"
#include "platoon/core/config_error.hpp"

namespace platoon {

int aprilTagCodes(TagFamily family) {
  apriltag_family_t* fam = createAprilTagFamily(family);
  const int n = static_cast<int>(fam->ncodes);
  destroyAprilTagFamily(family, fam);
  return n;
}

AprilTagBitmap aprilTagTexture(TagFamily family, int id, int pixels_per_module) {
  apriltag_family_t* fam = createAprilTagFamily(family);
  if (id < 0 || static_cast<uint32_t>(id) >= fam->ncodes) {
    const uint32_t n = fam->ncodes;
    destroyAprilTagFamily(family, fam);
    throw ConfigError("marker.tag_id", "id " + std::to_string(id) + " not in family " + toString(family) + " (0.." +
                                           std::to_string(n - 1) + ")");
  }
  image_u8_t* bits = apriltag_to_image(fam, static_cast<uint32_t>(id));
  const unsigned n = static_cast<unsigned>(bits->width);
  const unsigned k = static_cast<unsigned>(std::max(1, pixels_per_module));
  AprilTagBitmap out;
  out.total_width = fam->total_width;
  out.width_at_border = fam->width_at_border;
  out.texture.resize(n * k, n * k);
  for (unsigned r = 0; r < n * k; ++r)
    for (unsigned c = 0; c < n * k; ++c)
      out.texture[r][c] = bits->buf[(r / k) * static_cast<unsigned>(bits->stride) + c / k];
  image_u8_destroy(bits);
  destroyAprilTagFamily(family, fam);
  return out;
}

double aprilTagPlateRatio(TagFamily family) {
  static std::mutex mutex;
  static std::map<TagFamily, double> ratios;
  const std::lock_guard<std::mutex> lock(mutex);
  auto it = ratios.find(family);
  if (it == ratios.end()) it = ratios.emplace(family, aprilTagTexture(family, 0, 1).plateSize(1.0)).first;
  return it->second;
}

std::shared_ptr<const GreyTexture> loadGreyTexture(const std::string& path, const std::string& key) {
  static std::mutex mutex;
  static std::map<std::string, std::shared_ptr<const GreyTexture>> cache;
  const std::lock_guard<std::mutex> lock(mutex);
  auto& t = cache[path];
  if (t) return t;
  vpImage<unsigned char> I;
  try {
    vpImageIo::read(I, path);
  } catch (const vpException& e) {  // missing, or not an image ViSP decodes
    cache.erase(path);
    throw ConfigError(key, "cannot read texture '" + path + "': " + e.getStringMessage());
  }
  if (I.getSize() == 0) {
    cache.erase(path);
    throw ConfigError(key, "texture '" + path + "' is empty");
  }
  auto g = std::make_shared<GreyTexture>();
  g->width = static_cast<int>(I.getWidth());
  g->height = static_cast<int>(I.getHeight());
  g->inv_width = 1.0 / g->width, g->inv_height = 1.0 / g->height;
  g->texels.resize(I.getSize());
  for (unsigned i = 0; i < I.getSize(); ++i) g->texels[i] = I.bitmap[i] / 255.0f;
  t = g;
  return t;
}

}  // namespace platoon
