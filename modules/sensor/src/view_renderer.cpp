#include "pilepick/sensor/view_renderer.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>
#include <stdexcept>

#include <embree3/rtcore.h>

#include "embree_device.h"
#include "pilepick/core/parallel.h"

namespace pilepick {
namespace {

// Corner k of a box has bit 0 set for +x, bit 1 for +y, bit 2 for +z. Faces go round
// their corners, so Embree's hit (u, v) runs along two edges of the face.
constexpr int kFaces[6][4] = {{0, 2, 6, 4}, {1, 5, 7, 3}, {0, 4, 5, 1}, {2, 3, 7, 6}, {0, 1, 3, 2}, {4, 6, 7, 5}};
constexpr int kFaceAxis[6] = {0, 0, 1, 1, 2, 2};
constexpr int kFaceSide[6] = {-1, 1, -1, 1, -1, 1};

// What shading needs of one quad: its colour and the lengths of its u and v edges.
struct QuadInfo {
  Rgb colour;
  float u_length = 0, v_length = 0;
};

// One Embree geometry and what its primitives look like.
// An opaque block as Embree's user geometry sees it.
struct BlockInfo {
  float lo[3], hi[3];
  Rgb colour;
};

struct Part {
  enum Kind { Quads, Curves, Blocks } kind = Quads;
  std::vector<QuadInfo> quads;    // per primitive (quads)
  std::vector<Rgb> segments;      // per primitive (curves)
  std::vector<BlockInfo> blocks;  // per primitive (blocks); Embree reads them in place
};

// A faint layer in the haze scene: how much each of its surfaces hides.
struct Haze {
  Rgb colour;
  float opacity = 0;
};

// Quads and their corners, gathered before they are handed to Embree.
struct QuadSoup {
  std::vector<float> vertices;  // x y z per corner, +1 float of padding Embree may read
  std::vector<unsigned> indices;  // 4 per quad
  std::vector<QuadInfo> info;

  void reserve(std::size_t corners, std::size_t quads) {
    vertices.reserve(vertices.size() + 3 * corners + 1);
    indices.reserve(indices.size() + 4 * quads);
    info.reserve(info.size() + quads);
  }

  void addBox(const Eigen::Vector3f corners[8], const Rgb& colour, const bool keep[6]) {
    // Only the corners of kept faces: a voxel of a surface shows one or two faces.
    int index[8] = {-1, -1, -1, -1, -1, -1, -1, -1};
    for (int f = 0; f < 6; ++f) {
      if (!keep[f]) continue;
      for (int i = 0; i < 4; ++i) {
        int& k = index[kFaces[f][i]];
        if (k < 0) {
          k = static_cast<int>(vertices.size() / 3);
          const Eigen::Vector3f& c = corners[kFaces[f][i]];
          vertices.insert(vertices.end(), {c.x(), c.y(), c.z()});
        }
        indices.push_back(static_cast<unsigned>(k));
      }
      info.push_back({colour, (corners[kFaces[f][1]] - corners[kFaces[f][0]]).norm(),
                      (corners[kFaces[f][3]] - corners[kFaces[f][0]]).norm()});
    }
  }
};

// Blocks on the grid of their own size (octree leaves, voxels) are keyed by their cell;
// a face between two equal blocks of a layer is hidden from every side.
bool gridCell(const ViewBlock& b, std::int64_t cell[3]) {
  for (int a = 0; a < 3; ++a) {
    const double s = b.size[a];
    if (!(s > 0) || s != b.size[0]) return false;
    const double x = b.centre[a] / s - 0.5;
    const double r = std::round(x);
    if (std::abs(x - r) > 1e-3 || std::abs(r) >= (1 << 19) - 1) return false;
    cell[a] = static_cast<std::int64_t>(r);
  }
  return true;
}

// 20 bits per axis and 4 for the block's edge, one of the first 16 edges met (octree
// levels, point sizes); blocks of further edges keep all their faces.
std::uint64_t keyOf(const std::int64_t cell[3], unsigned edge_index) {
  std::uint64_t k = edge_index;
  for (int a = 0; a < 3; ++a) k = k << 20 | static_cast<std::uint64_t>(cell[a] + (1 << 19));
  return k;
}

// Which faces of each block a neighbour of equal size covers: the blocks' keys sorted, the
// key of a face's neighbour differs from the block's by a constant, so one pointer per
// face direction walks the sorted keys once (no hashing, no cache misses).
std::vector<std::uint8_t> hiddenFaces(const std::vector<ViewBlock>& blocks) {
  std::vector<std::uint8_t> hidden(blocks.size(), 0);
  std::vector<std::pair<std::uint64_t, std::uint32_t>> keys;
  keys.reserve(blocks.size());
  std::vector<float> edges;  // the distinct edges met, at most 16
  for (std::size_t i = 0; i < blocks.size(); ++i) {
    std::int64_t cell[3];
    if (!gridCell(blocks[i], cell)) continue;
    const auto edge = static_cast<unsigned>(std::find(edges.begin(), edges.end(), blocks[i].size[0]) - edges.begin());
    if (edge == 16) continue;
    if (edge == edges.size()) edges.push_back(blocks[i].size[0]);
    keys.push_back({keyOf(cell, edge), static_cast<std::uint32_t>(i)});
  }
  std::sort(keys.begin(), keys.end());
  for (int f = 0; f < 6; ++f) {
    const std::uint64_t step = std::uint64_t{1} << (20 * (2 - kFaceAxis[f]));
    if (kFaceSide[f] > 0) {
      std::size_t j = 0;
      for (const auto& [key, i] : keys) {
        const std::uint64_t want = key + step;
        while (j < keys.size() && keys[j].first < want) ++j;
        if (j < keys.size() && keys[j].first == want) hidden[i] |= 1u << f;
      }
    } else {
      std::size_t j = keys.size();
      for (auto it = keys.rbegin(); it != keys.rend(); ++it) {
        const std::uint64_t want = it->first - step;
        while (j > 0 && keys[j - 1].first > want) --j;
        if (j > 0 && keys[j - 1].first == want) hidden[it->second] |= 1u << f;
      }
    }
  }
  return hidden;
}

// Corners of the faces a mask of kept faces (bit f: face f) uses.
int cornersOf(unsigned kept) {
  unsigned used = 0;
  for (int f = 0; f < 6; ++f)
    if (kept & (1u << f))
      for (int i = 0; i < 4; ++i) used |= 1u << kFaces[f][i];
  return __builtin_popcount(used);
}

void addBlocks(const std::vector<ViewBlock>& blocks, QuadSoup& soup) {
  const std::vector<std::uint8_t> hidden = hiddenFaces(blocks);
  int corners_of[64];
  for (unsigned m = 0; m < 64; ++m) corners_of[m] = cornersOf(m);
  std::size_t corners = 0, quads = 0;
  for (std::uint8_t h : hidden) {
    corners += static_cast<std::size_t>(corners_of[~h & 0x3f]);
    quads += static_cast<std::size_t>(6 - __builtin_popcount(h));
  }
  soup.reserve(corners, quads);
  for (std::size_t i = 0; i < blocks.size(); ++i) {
    if (hidden[i] == 0x3f) continue;
    const ViewBlock& b = blocks[i];
    bool keep[6];
    for (int f = 0; f < 6; ++f) keep[f] = !(hidden[i] & (1u << f));
    Eigen::Vector3f corners[8];
    for (int k = 0; k < 8; ++k)
      corners[k] = b.centre + 0.5f * Eigen::Vector3f((k & 1) ? b.size.x() : -b.size.x(), (k & 2) ? b.size.y() : -b.size.y(),
                                                     (k & 4) ? b.size.z() : -b.size.z());
    soup.addBox(corners, b.colour, keep);
  }
}

void addBoxes(const std::vector<ViewBox>& boxes, QuadSoup& soup) {
  const bool keep[6] = {true, true, true, true, true, true};
  soup.reserve(8 * boxes.size(), 6 * boxes.size());
  for (const ViewBox& x : boxes) {
    const Eigen::Matrix3d r = x.box.rotation.normalized().toRotationMatrix();
    Eigen::Vector3f corners[8];
    for (int k = 0; k < 8; ++k) {
      const Eigen::Vector3d local(((k & 1) ? 0.5 : -0.5) * x.box.size.x(), ((k & 2) ? 0.5 : -0.5) * x.box.size.y(),
                                  ((k & 4) ? 0.5 : -0.5) * x.box.size.z());
      corners[k] = (x.box.center + r * local).cast<float>();
    }
    soup.addBox(corners, x.colour, keep);
  }
}

// Opaque blocks are Embree user primitives, one box each: a million voxels would be several
// million quads, whose build would cost far more than the slab test below.
void blockBounds(const RTCBoundsFunctionArguments* args) {
  const BlockInfo& b = static_cast<const BlockInfo*>(args->geometryUserPtr)[args->primID];
  RTCBounds* o = args->bounds_o;
  o->lower_x = b.lo[0], o->lower_y = b.lo[1], o->lower_z = b.lo[2];
  o->upper_x = b.hi[0], o->upper_y = b.hi[1], o->upper_z = b.hi[2];
}

// The ray's entry into the block (a ray starting inside sees none of it): t, the entry
// face's normal and (u, v) across that face, as Embree reports a quad's.
void blockIntersect(const RTCIntersectFunctionNArguments* args) {
  const BlockInfo& b = static_cast<const BlockInfo*>(args->geometryUserPtr)[args->primID];
  RTCRayN* ray = RTCRayHitN_RayN(args->rayhit, args->N);
  RTCHitN* hit = RTCRayHitN_HitN(args->rayhit, args->N);
  for (unsigned i = 0; i < args->N; ++i) {
    if (!args->valid[i]) continue;
    const float o[3] = {RTCRayN_org_x(ray, args->N, i), RTCRayN_org_y(ray, args->N, i), RTCRayN_org_z(ray, args->N, i)};
    const float d[3] = {RTCRayN_dir_x(ray, args->N, i), RTCRayN_dir_y(ray, args->N, i), RTCRayN_dir_z(ray, args->N, i)};
    float t0 = -std::numeric_limits<float>::infinity(), t1 = std::numeric_limits<float>::infinity();
    int axis = -1;
    bool miss = false;
    for (int a = 0; a < 3 && !miss; ++a) {
      if (d[a] == 0.f) {
        miss = o[a] < b.lo[a] || o[a] > b.hi[a];
        continue;
      }
      const float inv = 1.f / d[a];
      float near = (b.lo[a] - o[a]) * inv, far = (b.hi[a] - o[a]) * inv;
      if (near > far) std::swap(near, far);
      if (near > t0) t0 = near, axis = a;
      t1 = std::min(t1, far);
      miss = t0 > t1;
    }
    if (miss || axis < 0 || t0 < RTCRayN_tnear(ray, args->N, i) || t0 >= RTCRayN_tfar(ray, args->N, i)) continue;
    RTCRayN_tfar(ray, args->N, i) = t0;
    const int a1 = (axis + 1) % 3, a2 = (axis + 2) % 3;
    float ng[3] = {0, 0, 0};
    ng[axis] = d[axis] > 0 ? -1.f : 1.f;
    RTCHitN_Ng_x(hit, args->N, i) = ng[0];
    RTCHitN_Ng_y(hit, args->N, i) = ng[1];
    RTCHitN_Ng_z(hit, args->N, i) = ng[2];
    RTCHitN_u(hit, args->N, i) = (o[a1] + t0 * d[a1] - b.lo[a1]) / (b.hi[a1] - b.lo[a1]);
    RTCHitN_v(hit, args->N, i) = (o[a2] + t0 * d[a2] - b.lo[a2]) / (b.hi[a2] - b.lo[a2]);
    RTCHitN_primID(hit, args->N, i) = args->primID;
    RTCHitN_geomID(hit, args->N, i) = args->geomID;
    RTCHitN_instID(hit, args->N, i, 0) = args->context->instID[0];
  }
}

// Counts, per faint layer, the surfaces a ray crosses, and lets it pass through them all.
struct HazeContext {
  RTCIntersectContext base;
  int crossings[8];
};

void countCrossing(const RTCFilterFunctionNArguments* args) {
  auto* ctx = reinterpret_cast<HazeContext*>(args->context);
  for (unsigned i = 0; i < args->N; ++i) {
    if (!args->valid[i]) continue;
    args->valid[i] = 0;
    const unsigned g = RTCHitN_geomID(args->hit, args->N, i);
    if (g < 8) ++ctx->crossings[g];
  }
}

constexpr std::size_t kMaxHazeLayers = 8;

}  // namespace

struct ViewRenderer::Impl {
  RTCScene opaque = nullptr;
  RTCScene haze = nullptr;
  std::vector<Part> parts;  // by geometry id of `opaque`
  std::vector<Haze> hazes;  // by geometry id of `haze`
  std::vector<std::vector<float>> buffers;     // corners Embree shares
  std::vector<std::vector<unsigned>> indices;  // quads Embree shares
  std::size_t primitives = 0;

  ~Impl() {
    if (opaque) rtcReleaseScene(opaque);
    if (haze) rtcReleaseScene(haze);
  }

  // Embree reads the soup's arrays where they are (no copy): they live as long as the scene.
  unsigned attachQuads(RTCScene scene, QuadSoup& soup, RTCFilterFunctionN filter = nullptr) {
    const RTCDevice dev = sensor_detail::embreeDevice();
    RTCGeometry g = rtcNewGeometry(dev, RTC_GEOMETRY_TYPE_QUAD);
    const std::size_t corners = soup.vertices.size() / 3;
    soup.vertices.push_back(0.f);  // Embree loads the last corner as 16 bytes
    rtcSetSharedGeometryBuffer(g, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT3, soup.vertices.data(), 0,
                               3 * sizeof(float), corners);
    rtcSetSharedGeometryBuffer(g, RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT4, soup.indices.data(), 0,
                               4 * sizeof(unsigned), soup.info.size());
    if (filter) rtcSetGeometryIntersectFilterFunction(g, filter);
    rtcCommitGeometry(g);
    const unsigned id = rtcAttachGeometry(scene, g);
    rtcReleaseGeometry(g);
    primitives += soup.info.size();
    buffers.push_back(std::move(soup.vertices));
    indices.push_back(std::move(soup.indices));
    return id;
  }

  unsigned attachBlocks(RTCScene scene, Part& part) {
    RTCGeometry g = rtcNewGeometry(sensor_detail::embreeDevice(), RTC_GEOMETRY_TYPE_USER);
    rtcSetGeometryUserPrimitiveCount(g, static_cast<unsigned>(part.blocks.size()));
    rtcSetGeometryUserData(g, part.blocks.data());
    rtcSetGeometryBoundsFunction(g, blockBounds, part.blocks.data());
    rtcSetGeometryIntersectFunction(g, blockIntersect);
    rtcCommitGeometry(g);
    const unsigned id = rtcAttachGeometry(scene, g);
    rtcReleaseGeometry(g);
    primitives += part.blocks.size();
    return id;
  }

  unsigned attachTubes(RTCScene scene, const std::vector<ViewTube>& tubes, Part& part) {
    std::vector<float> vertices;
    std::vector<unsigned> starts;
    for (const ViewTube& t : tubes) {
      for (std::size_t i = 0; i < t.points.size(); ++i) {
        if (i + 1 < t.points.size()) {
          starts.push_back(static_cast<unsigned>(vertices.size() / 4));
          part.segments.push_back(t.colour);
        }
        vertices.insert(vertices.end(), {t.points[i].x(), t.points[i].y(), t.points[i].z(), t.radius});
      }
    }
    const RTCDevice dev = sensor_detail::embreeDevice();
    RTCGeometry g = rtcNewGeometry(dev, RTC_GEOMETRY_TYPE_ROUND_LINEAR_CURVE);
    auto* v = static_cast<float*>(rtcSetNewGeometryBuffer(g, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT4,
                                                          4 * sizeof(float), vertices.size() / 4));
    std::copy(vertices.begin(), vertices.end(), v);
    auto* s = static_cast<unsigned*>(
        rtcSetNewGeometryBuffer(g, RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT, sizeof(unsigned), starts.size()));
    std::copy(starts.begin(), starts.end(), s);
    rtcCommitGeometry(g);
    const unsigned id = rtcAttachGeometry(scene, g);
    rtcReleaseGeometry(g);
    primitives += starts.size();
    return id;
  }
};

ViewRenderer::ViewRenderer(const ViewScene& scene) : impl_(std::make_unique<Impl>()) {
  const RTCDevice dev = sensor_detail::embreeDevice();
  impl_->opaque = rtcNewScene(dev);
  impl_->haze = rtcNewScene(dev);
  for (const ViewLayer& layer : scene.layers) {
    if (!layer.visible) continue;
    if (layer.opacity < 1.f) {
      // Tubes of a faint layer are left out: a haze has no lines.
      QuadSoup soup;
      addBlocks(layer.blocks, soup);
      addBoxes(layer.boxes, soup);
      if (soup.info.empty() || !(layer.opacity > 0.f) || impl_->hazes.size() == kMaxHazeLayers) continue;
      const unsigned id = impl_->attachQuads(impl_->haze, soup, countCrossing);
      impl_->hazes.resize(id + 1);
      impl_->hazes[id] = {soup.info.front().colour, layer.opacity};
      continue;
    }
    const std::vector<std::uint8_t> hidden = hiddenFaces(layer.blocks);
    Part blocks;
    blocks.kind = Part::Blocks;
    for (std::size_t i = 0; i < layer.blocks.size(); ++i) {
      const ViewBlock& b = layer.blocks[i];
      if (hidden[i] == 0x3f || !(b.size.array() > 0.f).all()) continue;  // inside a solid, or flat
      BlockInfo info;
      // A hair larger than the block: neighbours overlap by it, so a ray along their
      // shared edge cannot slip between two float slab tests.
      for (int a = 0; a < 3; ++a) {
        const float half = 0.5f * b.size[a] * (1.f + 2e-4f);
        info.lo[a] = b.centre[a] - half;
        info.hi[a] = b.centre[a] + half;
      }
      info.colour = b.colour;
      blocks.blocks.push_back(info);
    }
    if (!blocks.blocks.empty()) {
      const unsigned id = impl_->attachBlocks(impl_->opaque, blocks);
      impl_->parts.resize(id + 1);
      impl_->parts[id] = std::move(blocks);  // the vector's storage, which Embree reads, stays put
    }
    QuadSoup soup;
    addBoxes(layer.boxes, soup);
    if (!soup.info.empty()) {
      const unsigned id = impl_->attachQuads(impl_->opaque, soup);
      Part part;
      part.quads = std::move(soup.info);
      impl_->parts.resize(id + 1);
      impl_->parts[id] = std::move(part);
    }
    const bool tubes = std::any_of(layer.tubes.begin(), layer.tubes.end(),
                                   [](const ViewTube& t) { return t.points.size() >= 2 && t.radius > 0; });
    if (tubes) {
      Part part;
      part.kind = Part::Curves;
      std::vector<ViewTube> drawn;
      for (const ViewTube& t : layer.tubes)
        if (t.points.size() >= 2 && t.radius > 0) drawn.push_back(t);
      const unsigned id = impl_->attachTubes(impl_->opaque, drawn, part);
      impl_->parts.resize(id + 1);
      impl_->parts[id] = std::move(part);
    }
  }
  // Beyond a million primitives a quick build beats a tight one: the pictures are few.
  if (impl_->primitives > 1000000) rtcSetSceneBuildQuality(impl_->opaque, RTC_BUILD_QUALITY_LOW);
  rtcCommitScene(impl_->opaque);
  rtcCommitScene(impl_->haze);
}

ViewRenderer::~ViewRenderer() = default;

std::size_t ViewRenderer::primitives() const { return impl_->primitives; }

namespace {

// The ray of pixel (u, v), its direction scaled so that the hit distance is the Z-depth.
void pixelRay(const CameraModel& c, int u, int v, RTCRay& ray) {
  const Eigen::Vector3d d = c.pose.linear() * Eigen::Vector3d((u - c.cx) / c.fx, (v - c.cy) / c.fy, 1.0);
  const Eigen::Vector3d o = c.pose.translation();
  ray.org_x = static_cast<float>(o.x());
  ray.org_y = static_cast<float>(o.y());
  ray.org_z = static_cast<float>(o.z());
  ray.dir_x = static_cast<float>(d.x());
  ray.dir_y = static_cast<float>(d.y());
  ray.dir_z = static_cast<float>(d.z());
  ray.tnear = 0.f;
  ray.tfar = std::numeric_limits<float>::infinity();
  ray.time = 0.f;
  ray.mask = 0xffffffffu;
  ray.id = 0;
  ray.flags = 0;
}

void checkCamera(const CameraModel& c) {
  if (c.width < 1 || c.height < 1 || c.width > 16384 || c.height > 16384 || !(c.fx > 0) || !(c.fy > 0))
    throw std::invalid_argument("view: the camera needs a size of 1 to 16384 px and positive focal lengths");
}

}  // namespace

Image<std::uint8_t> ViewRenderer::render(const CameraModel& camera, const ViewRenderOptions& options) const {
  checkCamera(camera);
  Image<std::uint8_t> image(camera.width, camera.height, 3);
  const Eigen::Vector3f light = Eigen::Vector3f(0.3f, -0.5f, 1.f).normalized();
  const float pixel = static_cast<float>(1.0 / std::min(camera.fx, camera.fy));  // metres per px at depth 1
  const Impl& m = *impl_;
  forEachIndex(static_cast<std::size_t>(camera.height), options.threads, [&](std::size_t row) {
    const int v = static_cast<int>(row);
    RTCIntersectContext plain;
    rtcInitIntersectContext(&plain);
    HazeContext haze;
    for (int u = 0; u < camera.width; ++u) {
      RTCRayHit rh;
      pixelRay(camera, u, v, rh.ray);
      rh.hit.geomID = RTC_INVALID_GEOMETRY_ID;
      rtcIntersect1(m.opaque, &plain, &rh);
      float c[3] = {static_cast<float>(options.background[0]), static_cast<float>(options.background[1]),
                    static_cast<float>(options.background[2])};
      const float depth = rh.ray.tfar;
      if (rh.hit.geomID != RTC_INVALID_GEOMETRY_ID) {
        const Part& part = m.parts[rh.hit.geomID];
        Eigen::Vector3f n(rh.hit.Ng_x, rh.hit.Ng_y, rh.hit.Ng_z);
        const Eigen::Vector3f d(rh.ray.dir_x, rh.ray.dir_y, rh.ray.dir_z);
        n.normalize();
        if (n.dot(d) > 0) n = -n;
        float shade = 0.30f + 0.55f * std::max(0.f, n.dot(light)) + 0.15f * std::abs(n.dot(d.normalized()));
        Rgb colour;
        float u_length = 0, v_length = 0;
        if (part.kind == Part::Curves) {
          colour = part.segments[rh.hit.primID];
        } else if (part.kind == Part::Blocks) {
          const BlockInfo& b = part.blocks[rh.hit.primID];
          colour = b.colour;
          const int axis = std::abs(rh.hit.Ng_x) > 0.5f ? 0 : std::abs(rh.hit.Ng_y) > 0.5f ? 1 : 2;
          u_length = b.hi[(axis + 1) % 3] - b.lo[(axis + 1) % 3];
          v_length = b.hi[(axis + 2) % 3] - b.lo[(axis + 2) % 3];
        } else {
          const QuadInfo& q = part.quads[rh.hit.primID];
          colour = q.colour;
          u_length = q.u_length;
          v_length = q.v_length;
        }
        const float px = pixel * depth;  // one pixel, in metres, at the hit
        if (options.outlines && part.kind != Part::Curves && u_length >= 3 * px && v_length >= 3 * px) {
          const float edge = std::min({rh.hit.u * u_length, (1 - rh.hit.u) * u_length, rh.hit.v * v_length,
                                       (1 - rh.hit.v) * v_length});
          if (edge < 0.75f * px) shade *= 0.6f;
        }
        for (int k = 0; k < 3; ++k) c[k] = std::min(255.f, colour[k] * shade);
      }
      if (!m.hazes.empty()) {
        RTCRayHit hz;
        pixelRay(camera, u, v, hz.ray);
        hz.ray.tfar = depth;
        hz.hit.geomID = RTC_INVALID_GEOMETRY_ID;
        rtcInitIntersectContext(&haze.base);
        std::fill(std::begin(haze.crossings), std::end(haze.crossings), 0);
        rtcIntersect1(m.haze, &haze.base, &hz);
        // Order-free: each crossing of a layer's surface lets (1 - opacity) through.
        for (std::size_t g = 0; g < m.hazes.size(); ++g) {
          if (!haze.crossings[g]) continue;
          const float a = 1.f - std::pow(1.f - m.hazes[g].opacity, static_cast<float>(haze.crossings[g]));
          for (int k = 0; k < 3; ++k) c[k] = c[k] * (1 - a) + m.hazes[g].colour[k] * a;
        }
      }
      for (int k = 0; k < 3; ++k) image.at(u, v, k) = static_cast<std::uint8_t>(std::lround(c[k]));
    }
  });
  return image;
}

void ViewRenderer::castBare(const CameraModel& camera, std::vector<float>& t, int threads) const {
  checkCamera(camera);
  t.assign(static_cast<std::size_t>(camera.width) * camera.height, 0.f);
  forEachIndex(static_cast<std::size_t>(camera.height), threads, [&](std::size_t row) {
    RTCIntersectContext ctx;
    rtcInitIntersectContext(&ctx);
    for (int u = 0; u < camera.width; ++u) {
      RTCRayHit rh;
      pixelRay(camera, u, static_cast<int>(row), rh.ray);
      rh.hit.geomID = RTC_INVALID_GEOMETRY_ID;
      rtcIntersect1(impl_->opaque, &ctx, &rh);
      t[row * camera.width + u] = rh.ray.tfar;
    }
  });
}

std::vector<CameraModel> standardViews(const Eigen::AlignedBox3f& bounds, const std::vector<std::string>& names,
                                       int width, int height) {
  if (bounds.isEmpty()) throw std::invalid_argument("view: nothing to frame");
  if (width < 16 || height < 16) throw std::invalid_argument("view: a view needs at least 16 x 16 px");
  const Eigen::Vector3d centre = bounds.center().cast<double>();
  const double radius = std::max(1e-3, 0.5 * static_cast<double>(bounds.diagonal().norm()));
  constexpr double kHalfAngle = 0.3;  // rad: the sphere around the bounds fills the smaller side
  const double distance = radius / std::sin(kHalfAngle);
  const double f = 0.5 * std::min(width, height) / std::tan(kHalfAngle);
  std::vector<CameraModel> views;
  for (const std::string& name : names) {
    Eigen::Vector3d from, up = Eigen::Vector3d::UnitZ();
    if (name == "top") {
      from = Eigen::Vector3d::UnitZ();
      up = Eigen::Vector3d::UnitY();
    } else if (name == "front") {
      from = -Eigen::Vector3d::UnitY();
    } else if (name == "side") {
      from = Eigen::Vector3d::UnitX();
    } else if (name == "iso") {
      from = Eigen::Vector3d(-1, -1, 1).normalized();
    } else {
      throw std::invalid_argument("view: unknown view \"" + name + "\" (top, front, side, iso)");
    }
    CameraModel c;
    c.width = width;
    c.height = height;
    c.fx = c.fy = f;
    c.cx = 0.5 * (width - 1);
    c.cy = 0.5 * (height - 1);
    c.near = std::max(1e-3, distance - 2 * radius);
    c.far = distance + 2 * radius;
    c.pose = lookAt(centre + distance * from, centre, up);
    views.push_back(c);
  }
  return views;
}

}  // namespace pilepick
