#include "pilepick/sensor/depth_camera.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <thread>

#include <embree3/rtcore.h>
#include <omp.h>

#include "pilepick/scene/catalog.h"
#include "pilepick/scene/scene.h"
#include "pilepick/sensor/depth_noise.h"

namespace pilepick {
namespace {

// One Embree device for the process: creating one costs milliseconds.
RTCDevice device() {
  static RTCDevice dev = [] {
    RTCDevice d = rtcNewDevice(nullptr);
    if (!d) throw std::runtime_error("Embree: cannot create device");
    return d;
  }();
  return dev;
}

int threadCount(int requested) {
  return requested > 0 ? requested : static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
}

// The nearest surface along a ray and the set of objects the ray passes through.
// Extends the intersect context so the filter can reach the ray's record.
struct AllHitsContext {
  RTCIntersectContext base;
  const std::uint16_t* instance_of_geometry;
  std::uint64_t* objects;  // bit (instance - 1) set when the ray meets that object
  float t;
  unsigned geom;
  unsigned prim;
  float ng[3];
};

// Records the hit and rejects it, so traversal goes on to every surface on the ray.
// Ties in distance go to the lower (geometry, primitive), whatever the BVH's order.
void collectAllHits(const RTCFilterFunctionNArguments* args) {
  auto* ctx = reinterpret_cast<AllHitsContext*>(args->context);
  for (unsigned i = 0; i < args->N; ++i) {
    if (!args->valid[i]) continue;
    const unsigned g = RTCHitN_geomID(args->hit, args->N, i);
    const unsigned p = RTCHitN_primID(args->hit, args->N, i);
    const float t = RTCRayN_tfar(args->ray, args->N, i);
    const std::uint16_t inst = ctx->instance_of_geometry[g];
    if (inst) ctx->objects[(inst - 1) >> 6] |= std::uint64_t{1} << ((inst - 1) & 63);
    if (t < ctx->t || (t == ctx->t && (g < ctx->geom || (g == ctx->geom && p < ctx->prim)))) {
      ctx->t = t;
      ctx->geom = g;
      ctx->prim = p;
      ctx->ng[0] = RTCHitN_Ng_x(args->hit, args->N, i);
      ctx->ng[1] = RTCHitN_Ng_y(args->hit, args->N, i);
      ctx->ng[2] = RTCHitN_Ng_z(args->hit, args->N, i);
    }
    args->valid[i] = 0;
  }
}

// Linear shading value to 8-bit sRGB.
std::uint8_t toSrgb8(float linear) {
  const float c = std::clamp(linear, 0.f, 1.f);
  const float s = c <= 0.0031308f ? 12.92f * c : 1.055f * std::pow(c, 1 / 2.4f) - 0.055f;
  return static_cast<std::uint8_t>(std::lround(s * 255));
}

}  // namespace

struct DepthCamera::Impl {
  RTCScene scene = nullptr;
  std::vector<Body> bodies;                  // index = geometry id
  std::vector<std::uint16_t> instance_of;    // geometry id -> instance (0 = background)
  std::vector<Eigen::Isometry3f> local_of;   // geometry id -> local_T_world
  std::size_t objects = 0;
  Eigen::Matrix3f rotation;                  // world_R_camera
  Eigen::Vector3f origin;

  // World direction of pixel (u, v), scaled so that its camera-frame z is 1: the
  // hit distance is then the pixel's Z-depth.
  Eigen::Vector3f direction(const CameraModel& c, int u, int v) const {
    const Eigen::Vector3f d((u - c.cx) / c.fx, (v - c.cy) / c.fy, 1.f);
    return rotation * d;
  }

  void initRay(RTCRayHit& rh, const Eigen::Vector3f& dir, const CameraModel& c) const {
    rh.ray.org_x = origin.x();
    rh.ray.org_y = origin.y();
    rh.ray.org_z = origin.z();
    rh.ray.dir_x = dir.x();
    rh.ray.dir_y = dir.y();
    rh.ray.dir_z = dir.z();
    rh.ray.tnear = static_cast<float>(c.near);
    rh.ray.tfar = static_cast<float>(c.far);
    rh.ray.mask = 0xffffffffu;
    rh.ray.flags = 0;
    rh.ray.time = 0;
    rh.hit.geomID = RTC_INVALID_GEOMETRY_ID;
    rh.hit.instID[0] = RTC_INVALID_GEOMETRY_ID;
  }
};

DepthCamera::DepthCamera(const CameraModel& camera, std::vector<Body> bodies)
    : camera_(camera), impl_(std::make_unique<Impl>()) {
  Impl& m = *impl_;
  m.bodies = std::move(bodies);
  m.rotation = camera.pose.linear().cast<float>();
  m.origin = camera.pose.translation().cast<float>();
  std::vector<bool> seen;
  for (const Body& b : m.bodies) {
    if (b.instance == 0) continue;
    if (b.instance > seen.size()) seen.resize(b.instance, false);
    if (seen[b.instance - 1]) throw std::invalid_argument("DepthCamera: instance used twice");
    seen[b.instance - 1] = true;
  }
  if (std::find(seen.begin(), seen.end(), false) != seen.end())
    throw std::invalid_argument("DepthCamera: instances must be 1..N without gaps");
  m.objects = seen.size();

  m.scene = rtcNewScene(device());
  rtcSetSceneFlags(m.scene, RTC_SCENE_FLAG_ROBUST | RTC_SCENE_FLAG_CONTEXT_FILTER_FUNCTION);
  for (std::size_t g = 0; g < m.bodies.size(); ++g) {
    const TriangleMesh& mesh = m.bodies[g].mesh;
    RTCGeometry geom = rtcNewGeometry(device(), RTC_GEOMETRY_TYPE_TRIANGLE);
    auto* v = static_cast<float*>(rtcSetNewGeometryBuffer(geom, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT3,
                                                          3 * sizeof(float), mesh.vertices.size()));
    for (std::size_t i = 0; i < mesh.vertices.size(); ++i)
      for (int k = 0; k < 3; ++k) v[3 * i + k] = mesh.vertices[i][k];
    auto* idx = static_cast<unsigned*>(rtcSetNewGeometryBuffer(geom, RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT3,
                                                               3 * sizeof(unsigned), mesh.triangles.size()));
    for (std::size_t i = 0; i < mesh.triangles.size(); ++i)
      for (int k = 0; k < 3; ++k) idx[3 * i + k] = mesh.triangles[i][k];
    rtcCommitGeometry(geom);
    rtcAttachGeometryByID(m.scene, geom, static_cast<unsigned>(g));
    rtcReleaseGeometry(geom);
    m.instance_of.push_back(m.bodies[g].instance);
    m.local_of.push_back(m.bodies[g].pose.inverse().cast<float>());
  }
  rtcCommitScene(m.scene);
}

DepthCamera::~DepthCamera() {
  if (impl_ && impl_->scene) rtcReleaseScene(impl_->scene);
}

void DepthCamera::castBare(std::vector<float>& t, int threads) const {
  const CameraModel& c = camera_;
  t.assign(static_cast<std::size_t>(c.width) * c.height, 0.f);
#pragma omp parallel for schedule(dynamic, 4) num_threads(threadCount(threads))
  for (int v = 0; v < c.height; ++v) {
    RTCIntersectContext ctx;
    rtcInitIntersectContext(&ctx);
    ctx.flags = RTC_INTERSECT_CONTEXT_FLAG_COHERENT;
    for (int u = 0; u < c.width; ++u) {
      RTCRayHit rh;
      impl_->initRay(rh, impl_->direction(c, u, v), c);
      rtcIntersect1(impl_->scene, &ctx, &rh);
      t[static_cast<std::size_t>(v) * c.width + u] = rh.ray.tfar;
    }
  }
}

Frame DepthCamera::render(const RenderOptions& options) const {
  const Impl& m = *impl_;
  const CameraModel& c = camera_;
  const int w = c.width, h = c.height;
  const float nan = std::numeric_limits<float>::quiet_NaN();
  Frame frame;
  frame.camera = c;
  frame.depth = Image<float>(w, h, 1, nan);
  const bool need_hits = options.masks || options.rgb;  // which surface each pixel sees
  const std::size_t words = (m.objects + 63) / 64;
  std::vector<std::uint64_t> object_bits(options.masks ? frame.depth.pixels() * words : 0, 0);
  std::vector<unsigned> nearest_geom(need_hits ? frame.depth.pixels() : 0, RTC_INVALID_GEOMETRY_ID);
  std::vector<Eigen::Vector3f> normal(options.rgb ? frame.depth.pixels() : 0);

#pragma omp parallel for schedule(dynamic, 4) num_threads(threadCount(options.threads))
  for (int v = 0; v < h; ++v) {
    AllHitsContext ctx;
    rtcInitIntersectContext(&ctx.base);
    ctx.base.flags = RTC_INTERSECT_CONTEXT_FLAG_COHERENT;
    ctx.base.filter = options.masks ? collectAllHits : nullptr;
    ctx.instance_of_geometry = m.instance_of.data();
    for (int u = 0; u < w; ++u) {
      const std::size_t i = static_cast<std::size_t>(v) * w + u;
      RTCRayHit rh;
      m.initRay(rh, m.direction(c, u, v), c);
      if (!options.masks) {  // first hit is enough without full masks
        rtcIntersect1(m.scene, &ctx.base, &rh);
        if (rh.hit.geomID == RTC_INVALID_GEOMETRY_ID) continue;
        frame.depth.data[i] = rh.ray.tfar;
        if (need_hits) nearest_geom[i] = rh.hit.geomID;
        if (options.rgb) normal[i] = Eigen::Vector3f(rh.hit.Ng_x, rh.hit.Ng_y, rh.hit.Ng_z);
        continue;
      }
      ctx.objects = &object_bits[i * words];
      ctx.t = std::numeric_limits<float>::infinity();
      ctx.geom = RTC_INVALID_GEOMETRY_ID;
      ctx.prim = RTC_INVALID_GEOMETRY_ID;
      rtcIntersect1(m.scene, &ctx.base, &rh);
      if (ctx.geom == RTC_INVALID_GEOMETRY_ID) continue;
      frame.depth.data[i] = ctx.t;
      nearest_geom[i] = ctx.geom;
      if (options.rgb) normal[i] = Eigen::Vector3f(ctx.ng[0], ctx.ng[1], ctx.ng[2]);
    }
  }

  if (options.masks) {
    frame.visible = Image<std::uint16_t>(w, h, 1, 0);
    for (std::size_t i = 0; i < nearest_geom.size(); ++i)
      if (nearest_geom[i] != RTC_INVALID_GEOMETRY_ID) frame.visible.data[i] = m.instance_of[nearest_geom[i]];
    frame.objects.resize(m.objects);
    for (const Body& b : m.bodies)
      if (b.instance) frame.objects[b.instance - 1] = {b.class_name, b.class_id, Mask(w, h, 1, 0)};
    for (std::size_t i = 0; i < frame.depth.pixels(); ++i)
      for (std::size_t k = 0; k < words; ++k)
        for (std::uint64_t bits = object_bits[i * words + k]; bits; bits &= bits - 1)
          frame.objects[k * 64 + __builtin_ctzll(bits)].full.data[i] = 1;
  }

  if (options.rgb) {
    // Lambert + ambient under a light from above and slightly behind the camera.
    const Eigen::Vector3f light = Eigen::Vector3f(0.25f, -0.35f, 1.f).normalized();
    frame.rgb = Image<std::uint8_t>(w, h, 3, 0);
#pragma omp parallel for schedule(dynamic, 8) num_threads(threadCount(options.threads))
    for (int v = 0; v < h; ++v)
      for (int u = 0; u < w; ++u) {
        const std::size_t i = static_cast<std::size_t>(v) * w + u;
        const unsigned g = nearest_geom[i];
        if (g == RTC_INVALID_GEOMETRY_ID) continue;
        const Eigen::Vector3f dir = m.direction(c, u, v);
        Eigen::Vector3f n = normal[i].normalized();
        if (n.dot(dir) > 0) n = -n;  // inner faces of bowls and cups face the camera too
        const Eigen::Vector3f world = m.origin + frame.depth.data[i] * dir;
        const Body& body = m.bodies[g];
        const Eigen::Vector3f albedo = body.appearance.albedo(m.local_of[g] * world, body.local_box);
        const float shade = 0.35f + 0.65f * std::max(0.f, n.dot(light));
        for (int k = 0; k < 3; ++k) frame.rgb.data[i * 3 + k] = toSrgb8(albedo[k] * shade);
      }
  }

  if (c.noise.enabled) frame.depth = applyDepthNoise(frame.depth, c.noise);
  frame.cloud = Image<float>(w, h, 3, nan);
  for (int v = 0; v < h; ++v)
    for (int u = 0; u < w; ++u) {
      const float z = frame.depth.at(u, v);
      if (std::isnan(z)) continue;
      frame.cloud.at(u, v, 0) = static_cast<float>(z * (u - c.cx) / c.fx);
      frame.cloud.at(u, v, 1) = static_cast<float>(z * (v - c.cy) / c.fy);
      frame.cloud.at(u, v, 2) = z;
    }
  return frame;
}

std::vector<Body> bodiesOf(const Scene& scene, const Catalog& catalog) {
  std::vector<Body> bodies;
  // The bin: grey-blue plastic with a fine checker so its floor has texture.
  Appearance bin_look;
  bin_look.colour = {0.30f, 0.38f, 0.48f};
  bin_look.label_colour = {0.26f, 0.33f, 0.42f};
  bin_look.pattern = LabelPattern::Checker;
  bin_look.count = 40;
  const TriangleMesh bin = binMesh(scene.bin);
  bodies.push_back({bin, bin_look, scene.bin.pose, bounds(transformed(bin, scene.bin.pose.inverse())), 0, "bin", 0});
  const TriangleMesh table = tableMesh(scene.bin);
  if (!table.triangles.empty()) {
    Appearance wood;
    wood.colour = {0.55f, 0.40f, 0.26f};
    wood.label_colour = {0.50f, 0.36f, 0.23f};
    wood.pattern = LabelPattern::Stripes;
    wood.count = 3;
    bodies.push_back({table, wood, scene.bin.pose, bounds(transformed(table, scene.bin.pose.inverse())), 0, "table", 0});
  }
  for (std::size_t i = 0; i < scene.objects.size(); ++i) {
    const SceneObject& o = scene.objects[i];
    const ObjectClass* cls = catalog.find(o.class_name);
    if (!cls) throw std::invalid_argument("bodiesOf: unknown class " + o.class_name);
    Body b;
    b.mesh = objectMesh(o, catalog);
    b.appearance = cls->appearance;
    if (o.colour) b.appearance.colour = *o.colour;
    b.pose = o.pose;
    b.local_box = bounds(transformed(cls->mesh, Eigen::Isometry3d::Identity(), o.scale));
    b.instance = static_cast<std::uint16_t>(i + 1);
    b.class_name = o.class_name;
    b.class_id = o.class_id;
    bodies.push_back(std::move(b));
  }
  return bodies;
}

Frame renderScene(const Scene& scene, const Catalog& catalog, const RenderOptions& options) {
  return DepthCamera(scene.camera, bodiesOf(scene, catalog)).render(options);
}

}  // namespace pilepick
