#include "render/OffscreenRenderer.h"

#include <Inventor/SbColor.h>
#include <Inventor/SbRotation.h>
#include <Inventor/SbViewportRegion.h>
#include <Inventor/SoOffscreenRenderer.h>
#include <Inventor/SoPrimitiveVertex.h>
#include <Inventor/actions/SoCallbackAction.h>
#include <Inventor/actions/SoGLRenderAction.h>
#include <Inventor/errors/SoDebugError.h>
#include <Inventor/nodes/SoDirectionalLight.h>
#include <Inventor/nodes/SoPerspectiveCamera.h>
#include <Inventor/nodes/SoSeparator.h>
#include <Inventor/nodes/SoShape.h>
#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>

#include "core/geometry/TriangleMesh.h"
#include "render/CoinInit.h"
#include "render/OsMesaContext.h"
#include "render/PngWriter.h"

namespace evograsp::render {

namespace {

constexpr int kMaxSide = 8192;
constexpr double kPi = 3.14159265358979323846;

SbVec3f toSb(const Eigen::Vector3d& v) {
  return SbVec3f(static_cast<float>(v.x()), static_cast<float>(v.y()), static_cast<float>(v.z()));
}

// Camera frame columns: x right, y up, z toward the viewer (Coin cameras look along -z).
Eigen::Matrix3d cameraAxes(const Eigen::Vector3d& view_direction, const Eigen::Vector3d& up) {
  Eigen::Vector3d z = view_direction.normalized();
  Eigen::Vector3d x = up.cross(z);
  if (x.norm() < 1e-6) {
    // Looking along `up`: any perpendicular will do, pick the least aligned world axis.
    Eigen::Vector3d other = Eigen::Vector3d::Zero();
    Eigen::Index k = 0;
    z.cwiseAbs().minCoeff(&k);
    other[k] = 1.0;
    x = other.cross(z);
  }
  x.normalize();
  Eigen::Matrix3d R;
  R.col(0) = x;
  R.col(1) = z.cross(x);
  R.col(2) = z;
  return R;
}

// World-space vertices of every shape under `node`, as the GL pass would draw them.
std::vector<Eigen::Vector3d> scenePoints(SoNode* node, const SbViewportRegion& viewport) {
  std::vector<Eigen::Vector3d> points;
  SoCallbackAction action(viewport);
  action.addTriangleCallback(
      SoShape::getClassTypeId(),
      [](void* data, SoCallbackAction* a, const SoPrimitiveVertex* v1, const SoPrimitiveVertex* v2,
         const SoPrimitiveVertex* v3) {
        auto* out = static_cast<std::vector<Eigen::Vector3d>*>(data);
        for (const SoPrimitiveVertex* v : {v1, v2, v3}) {
          SbVec3f p;
          a->getModelMatrix().multVecMatrix(v->getPoint(), p);
          out->emplace_back(p[0], p[1], p[2]);
        }
      },
      &points);
  action.apply(node);
  return points;
}

// Places the camera so that every point projects inside `fill` of the image, centred. Coin's
// viewAll fits the bounding sphere instead, which leaves long or oblique scenes small.
void fitCamera(SoPerspectiveCamera* camera, const std::vector<Eigen::Vector3d>& points,
               const RenderOptions& o) {
  const Eigen::Matrix3d R = cameraAxes(o.view_direction, o.up);
  Aabb box;
  for (const auto& p : points) box.extend(p);
  const Eigen::Vector3d centre = box.center();
  const double radius = std::max(0.5 * box.size().norm(), 1e-3);
  std::vector<Eigen::Vector3d> local;
  local.reserve(points.size());
  for (const auto& p : points) local.push_back(R.transpose() * (p - centre));

  const double aspect = static_cast<double>(o.width) / o.height;
  const double half_fov = 0.5 * o.vertical_fov_deg * kPi / 180.0;
  // Coin widens the view volume for portrait viewports so that heightAngle spans the width.
  const double tan_v = std::tan(half_fov) * std::max(1.0, 1.0 / aspect) * o.fill;
  const double tan_h = tan_v * aspect;

  // Distance for the current sideways shift, then re-centre the projected extent; a few
  // rounds settle it, perspective makes the exact answer not worth solving for.
  double shift_x = 0.0, shift_y = 0.0, distance = 0.0, nearest = 0.0;
  for (int round = 0; round < 4; ++round) {
    distance = 0.0;
    nearest = -radius;
    for (const auto& c : local) {
      distance = std::max({distance, c.z() + std::abs(c.x() - shift_x) / tan_h,
                           c.z() + std::abs(c.y() - shift_y) / tan_v});
      nearest = std::max(nearest, c.z());
    }
    double u0 = 1e300, u1 = -1e300, v0 = 1e300, v1 = -1e300;
    for (const auto& c : local) {
      const double depth = std::max(distance - c.z(), 1e-6);
      u0 = std::min(u0, (c.x() - shift_x) / depth);
      u1 = std::max(u1, (c.x() - shift_x) / depth);
      v0 = std::min(v0, (c.y() - shift_y) / depth);
      v1 = std::max(v1, (c.y() - shift_y) / depth);
    }
    shift_x += 0.5 * (u0 + u1) * distance;
    shift_y += 0.5 * (v0 + v1) * distance;
  }
  const Eigen::Vector3d eye = centre + R * Eigen::Vector3d(shift_x, shift_y, distance);
  const Eigen::Quaterniond q(R);
  camera->position.setValue(toSb(eye));
  camera->orientation.setValue(SbRotation(static_cast<float>(q.x()), static_cast<float>(q.y()),
                                          static_cast<float>(q.z()), static_cast<float>(q.w())));
  camera->heightAngle = static_cast<float>(2.0 * half_fov);
  camera->focalDistance = static_cast<float>(distance);
  // Clipping planes hug the scene so that the depth buffer keeps its precision.
  camera->nearDistance =
      static_cast<float>(std::max(0.01 * radius, distance - nearest - 0.05 * radius));
  camera->farDistance = static_cast<float>(distance + 2.2 * radius);
}

// Coin probes for a GLX context even when OSMesa supplies it and warns that there is none;
// that warning is expected here, anything else goes on to whoever handled Coin's messages.
class GlxWarningFilter {
 public:
  GlxWarningFilter()
      : previous_(SoDebugError::getHandlerCallback()),
        previous_data_(SoDebugError::getHandlerData()) {
    SoDebugError::setHandlerCallback(&filter, this);
  }
  ~GlxWarningFilter() { SoDebugError::setHandlerCallback(previous_, previous_data_); }
  GlxWarningFilter(const GlxWarningFilter&) = delete;
  GlxWarningFilter& operator=(const GlxWarningFilter&) = delete;

 private:
  static void filter(const SoError* error, void* data) {
    const auto* self = static_cast<const GlxWarningFilter*>(data);
    const SbString& text = error->getDebugString();
    if (text.find("glxglue") >= 0) return;
    if (self->previous_) self->previous_(error, self->previous_data_);
  }
  SoErrorCB* previous_;
  void* previous_data_;
};

SoDirectionalLight* light(const Eigen::Matrix3d& R, const Eigen::Vector3d& in_camera,
                          float intensity) {
  auto* l = new SoDirectionalLight;
  l->direction.setValue(toSb(R * in_camera.normalized()));
  l->intensity = intensity;
  return l;
}

}  // namespace

bool renderToRgba(SoNode* scene, const RenderOptions& o, std::vector<std::uint8_t>& rgba,
                  std::string& error) {
  if (!scene) {
    error = "nothing to render: no scene";
    return false;
  }
  if (o.width < 1 || o.height < 1 || o.width > kMaxSide || o.height > kMaxSide) {
    error = "image size " + std::to_string(o.width) + "x" + std::to_string(o.height) +
            " is outside 1..." + std::to_string(kMaxSide);
    return false;
  }
  if (!(o.view_direction.norm() > 1e-9) || !o.view_direction.allFinite() || !o.up.allFinite()) {
    error = "the view direction must be a finite, non-zero vector";
    return false;
  }
  int ss = std::clamp(o.supersample, 1, 4);
  while (ss > 1 && std::max(o.width, o.height) * ss > kMaxSide) --ss;
  const int w = o.width * ss, h = o.height * ss;

  initCoin();
  installOsMesaOffscreen();

  // The caller keeps ownership: a scene handed in unreferenced must survive our root.
  scene->ref();
  SoSeparator* root = new SoSeparator;
  root->ref();
  auto* camera = new SoPerspectiveCamera;
  root->addChild(camera);
  // A key light from over the viewer's left shoulder and a weak fill from the right, both
  // fixed to the camera, so the shading reads the same from any view direction.
  const Eigen::Matrix3d R = cameraAxes(o.view_direction, o.up);
  root->addChild(light(R, {0.35, -0.45, -1.0}, 0.85f));
  root->addChild(light(R, {-0.6, 0.2, -0.5}, 0.35f));
  root->addChild(scene);

  const SbViewportRegion viewport(static_cast<short>(w), static_cast<short>(h));
  std::vector<Eigen::Vector3d> points = scenePoints(o.fit ? o.fit : scene, viewport);
  if (points.empty()) points = {Eigen::Vector3d::Constant(-50), Eigen::Vector3d::Constant(50)};
  fitCamera(camera, points, o);

  SoOffscreenRenderer renderer(viewport);
  renderer.setComponents(SoOffscreenRenderer::RGB);
  renderer.setBackgroundColor(SbColor(o.background.x(), o.background.y(), o.background.z()));
  // Translucent glass must blend over what lies behind it, in depth order.
  renderer.getGLRenderAction()->setTransparencyType(SoGLRenderAction::SORTED_OBJECT_BLEND);
  bool ok = false;
  {
    const GlxWarningFilter quiet;
    ok = renderer.render(root);
  }
  root->unref();
  scene->unrefNoDelete();
  if (!ok) {
    error = "offscreen rendering failed (no OSMesa context of " + std::to_string(w) + "x" +
            std::to_string(h) + ")";
    return false;
  }

  // Average each ss × ss block, flipping GL's bottom-up rows to the top-down order of images.
  const unsigned char* src = renderer.getBuffer();
  rgba.assign(static_cast<std::size_t>(o.width) * o.height * 4, 255);
  const int samples = ss * ss;
  for (int y = 0; y < o.height; ++y) {
    for (int x = 0; x < o.width; ++x) {
      int sum[3] = {0, 0, 0};
      for (int sy = 0; sy < ss; ++sy) {
        const int row = h - 1 - (y * ss + sy);
        const unsigned char* p = src + (static_cast<std::size_t>(row) * w + x * ss) * 3;
        for (int sx = 0; sx < ss; ++sx)
          for (int c = 0; c < 3; ++c) sum[c] += p[3 * sx + c];
      }
      std::uint8_t* out = rgba.data() + (static_cast<std::size_t>(y) * o.width + x) * 4;
      for (int c = 0; c < 3; ++c)
        out[c] = static_cast<std::uint8_t>((sum[c] + samples / 2) / samples);
    }
  }
  return true;
}

bool renderToPng(SoNode* scene, const RenderOptions& options, const std::string& path,
                 std::string& error) {
  std::vector<std::uint8_t> rgba;
  if (!renderToRgba(scene, options, rgba, error)) return false;
  return writePng(path, options.width, options.height, rgba, error);
}

bool renderToPng(SoNode* scene, int width, int height, const std::string& path,
                 std::string& error) {
  RenderOptions options;
  options.width = width;
  options.height = height;
  return renderToPng(scene, options, path, error);
}

}  // namespace evograsp::render
