#include "render/GraspScene.h"

#include <Inventor/SbRotation.h>
#include <Inventor/SbVec3f.h>
#include <Inventor/nodes/SoAnnotation.h>
#include <Inventor/nodes/SoBaseColor.h>
#include <Inventor/nodes/SoComplexity.h>
#include <Inventor/nodes/SoCone.h>
#include <Inventor/nodes/SoCoordinate3.h>
#include <Inventor/nodes/SoCylinder.h>
#include <Inventor/nodes/SoDepthBuffer.h>
#include <Inventor/nodes/SoFont.h>
#include <Inventor/nodes/SoGroup.h>
#include <Inventor/nodes/SoIndexedFaceSet.h>
#include <Inventor/nodes/SoLightModel.h>
#include <Inventor/nodes/SoMaterial.h>
#include <Inventor/nodes/SoOrthographicCamera.h>
#include <Inventor/nodes/SoRotation.h>
#include <Inventor/nodes/SoScale.h>
#include <Inventor/nodes/SoSeparator.h>
#include <Inventor/nodes/SoShapeHints.h>
#include <Inventor/nodes/SoSphere.h>
#include <Inventor/nodes/SoSwitch.h>
#include <Inventor/nodes/SoText2.h>
#include <Inventor/nodes/SoTransform.h>
#include <Inventor/nodes/SoTranslation.h>
#include <algorithm>
#include <cmath>
#include <set>

#include "core/Errors.h"
#include "core/kinematics/HandState.h"
#include "render/CoinInit.h"

namespace evograsp::render {

namespace {

// Sizes in mm, chosen to read well next to a ~200 mm object and a Barrett-sized hand.
constexpr double kPi = 3.14159265358979323846;
constexpr float kArrowLength = 60.0f;
constexpr float kArrowHeadLength = 14.0f;
constexpr float kArrowShaftRadius = 1.2f;
constexpr float kArrowHeadRadius = 3.5f;
// Elitists are the arrows a user looks for among a hundred others: thicker and longer.
constexpr float kElitistWidthScale = 2.2f;
constexpr float kElitistLengthScale = 1.5f;
constexpr float kContactRadius = 2.5f;
constexpr double kFrictionConeHeight = 15.0;
constexpr float kVirtualContactRadius = 1.6f;
constexpr float kVirtualNormalLength = 8.0f;
// Faceted CAD meshes look best smooth within a facet fan but keep their real edges.
constexpr float kCreaseAngle = 0.6f;

const Eigen::Vector3f kCollidingRed(0.9f, 0.12f, 0.1f);

SbVec3f toSb(const Eigen::Vector3d& v) {
  return SbVec3f(static_cast<float>(v.x()), static_cast<float>(v.y()), static_cast<float>(v.z()));
}

SbVec3f toSb(const Eigen::Vector3f& v) {
  return SbVec3f(v.x(), v.y(), v.z());
}

void setPose(SoTransform* t, const Eigen::Isometry3d& X) {
  const Eigen::Quaterniond q(X.linear());
  t->translation.setValue(toSb(Eigen::Vector3d(X.translation())));
  // SbRotation takes the vector part first and the scalar last.
  t->rotation.setValue(SbRotation(static_cast<float>(q.x()), static_cast<float>(q.y()),
                                  static_cast<float>(q.z()), static_cast<float>(q.w())));
}

void applyLook(SoMaterial* m, const MaterialLook& look) {
  m->diffuseColor.setValue(toSb(look.diffuse));
  m->ambientColor.setValue(toSb(Eigen::Vector3f(0.35f * look.diffuse)));
  m->specularColor.setValue(toSb(look.specular));
  m->shininess.setValue(look.shininess);
  m->transparency.setValue(look.transparency);
}

SoMaterial* makeMaterial(const MaterialLook& look) {
  auto* m = new SoMaterial;
  applyLook(m, look);
  return m;
}

MaterialLook plainLook(const Eigen::Vector3f& diffuse, float transparency = 0.0f) {
  return {diffuse, Eigen::Vector3f::Constant(0.3f), 0.3f, transparency};
}

// Shading hints for meshes whose winding is right but which may be open: two-sided lighting
// (UNKNOWN_SHAPE_TYPE) so that a missing triangle does not show a black hole.
SoShapeHints* meshHints() {
  auto* h = new SoShapeHints;
  h->vertexOrdering = SoShapeHints::COUNTERCLOCKWISE;
  h->shapeType = SoShapeHints::UNKNOWN_SHAPE_TYPE;
  h->creaseAngle = kCreaseAngle;
  return h;
}

// The mesh's shape alone (hints, coordinates, faces): it takes the material in force where it
// is used, so one node serves the hand and its ghost copies.
SoSeparator* meshNode(const TriangleMesh& mesh) {
  auto* sep = new SoSeparator;
  sep->addChild(meshHints());
  auto* coords = new SoCoordinate3;
  coords->point.setNum(static_cast<int>(mesh.vertices.size()));
  SbVec3f* p = coords->point.startEditing();
  for (std::size_t i = 0; i < mesh.vertices.size(); ++i) p[i] = toSb(mesh.vertices[i]);
  coords->point.finishEditing();
  sep->addChild(coords);
  auto* faces = new SoIndexedFaceSet;
  faces->coordIndex.setNum(static_cast<int>(4 * mesh.triangles.size()));
  int32_t* idx = faces->coordIndex.startEditing();
  for (std::size_t t = 0; t < mesh.triangles.size(); ++t) {
    for (int k = 0; k < 3; ++k) idx[4 * t + static_cast<std::size_t>(k)] = mesh.triangles[t][k];
    idx[4 * t + 3] = SO_END_FACE_INDEX;
  }
  faces->coordIndex.finishEditing();
  sep->addChild(faces);
  return sep;
}

SoLightModel* lightless() {
  auto* model = new SoLightModel;
  model->model = SoLightModel::BASE_COLOR;
  return model;
}

SoSwitch* makeSwitch(SoNode* child, bool visible) {
  auto* s = new SoSwitch;
  s->addChild(child);
  s->whichChild = visible ? SO_SWITCH_ALL : SO_SWITCH_NONE;
  return s;
}

bool isOn(const SoSwitch* s) {
  return s->whichChild.getValue() != SO_SWITCH_NONE;
}

}  // namespace

MaterialLook materialLook(const std::string& name) {
  if (name == "wood") return {{0.62f, 0.42f, 0.24f}, {0.15f, 0.12f, 0.1f}, 0.1f, 0.0f};
  if (name == "glass") return {{0.68f, 0.84f, 1.0f}, {0.9f, 0.9f, 0.9f}, 0.8f, 0.55f};
  if (name == "plastic") return {{0.82f, 0.82f, 0.8f}, {0.5f, 0.5f, 0.5f}, 0.5f, 0.0f};
  if (name == "rubber") return {{0.22f, 0.22f, 0.23f}, {0.05f, 0.05f, 0.05f}, 0.05f, 0.0f};
  if (name == "metal") return {{0.6f, 0.63f, 0.67f}, {0.9f, 0.9f, 0.9f}, 0.7f, 0.0f};
  if (name == "stone") return {{0.52f, 0.51f, 0.48f}, {0.1f, 0.1f, 0.1f}, 0.1f, 0.0f};
  return {{0.65f, 0.65f, 0.65f}, {0.3f, 0.3f, 0.3f}, 0.3f, 0.0f};
}

GraspScene::GraspScene(const HandModel& hand, const ObjectModel& object) {
  initCoin();
  root_ = new SoSeparator;
  root_->ref();
  root_->setName("EvoGraspScene");
  content_ = new SoSeparator;
  root_->addChild(content_);
  framing_ = new SoGroup;
  framing_->ref();

  buildObject(object);
  buildHand(hand);

  buildArrowShapes();
  // The elitists come last, in an annotation: drawn after everything else and over it, so the
  // hand or the object never hides them.
  auto* population = new SoSeparator;
  population_ = new SoSeparator;
  population_->setName("population");
  population->addChild(population_);
  elitists_ = new SoAnnotation;
  elitists_->setName("elitists");
  population->addChild(elitists_);
  population_switch_ = makeSwitch(population, true);
  content_->addChild(population_switch_);

  auto* contacts = new SoSeparator;
  contact_markers_ = new SoSeparator;
  contact_markers_->setName("contact_markers");
  contacts->addChild(contact_markers_);
  cones_ = new SoSeparator;
  cones_->setName("friction_cones");
  cones_switch_ = makeSwitch(cones_, true);
  contacts->addChild(cones_switch_);
  content_->addChild(contacts);

  virtual_contacts_ = new SoSeparator;
  virtual_contacts_->setName("virtual_contacts");
  virtual_switch_ = makeSwitch(virtual_contacts_, true);
  content_->addChild(virtual_switch_);

  buildOverlay();
}

GraspScene::~GraspScene() {
  root_->unref();
  arrow_shape_->unref();
  arrow_blue_->unref();
  elitist_shape_->unref();
  for (SoSeparator* g : link_geometry_) g->unref();
  framing_->unref();
}

void GraspScene::buildObject(const ObjectModel& object) {
  auto* node = new SoSeparator;
  node->addChild(makeMaterial(materialLook(object.material.name)));
  node->addChild(meshNode(object.mesh));
  node->setName("object");
  content_->addChild(node);
  framing_->addChild(node);
}

void GraspScene::buildHand(const HandModel& hand) {
  auto* sep = new SoSeparator;
  sep->setName("hand");
  hand_transform_ = new SoTransform;
  sep->addChild(hand_transform_);
  for (const Link& link : hand.links) {
    auto* link_sep = new SoSeparator;
    auto* t = new SoTransform;
    link_sep->addChild(t);
    const MaterialLook look = materialLook(link.material.name);
    auto* material = makeMaterial(look);
    link_sep->addChild(material);
    SoSeparator* geometry = meshNode(link.mesh);
    geometry->ref();
    link_geometry_.push_back(geometry);
    link_sep->addChild(geometry);
    sep->addChild(link_sep);
    link_transforms_.push_back(t);
    link_materials_.push_back(material);
    link_looks_.push_back(look);
  }
  for (const VirtualContact& c : hand.virtual_contacts)
    hand_virtual_contacts_.push_back({c.link, c.p_L, c.n_L});
  hand_switch_ = makeSwitch(sep, true);
  content_->addChild(hand_switch_);
  final_grasps_ = new SoSeparator;
  final_grasps_->setName("final_grasps");
  content_->addChild(final_grasps_);
  framing_->addChild(hand_switch_);
  framing_->addChild(final_grasps_);

  // Until told otherwise, show the hand in its default posture rather than every link at the
  // palm origin.
  HandState state(hand);
  Eigen::VectorXd dofs(hand.dofCount());
  for (int i = 0; i < hand.dofCount(); ++i)
    dofs[i] = hand.dofs[static_cast<std::size_t>(i)].default_value;
  hand.clampDofs(dofs);
  setDofValues(hand, dofs, state);
  setHand(Eigen::Isometry3d::Identity(), state.X_HL);
}

void GraspScene::buildArrowShapes() {
  arrow_blue_ = makeMaterial(plainLook({0.12f, 0.3f, 0.95f}));
  arrow_blue_->ref();
  arrow_shape_ = new SoSeparator;
  arrow_shape_->ref();
  // Coin's cylinder and cone stand along +y; the arrow points along the frame's +z.
  auto* up = new SoRotation;
  up->rotation.setValue(SbVec3f(1, 0, 0), static_cast<float>(kPi / 2));
  arrow_shape_->addChild(up);
  auto* complexity = new SoComplexity;
  complexity->value = 0.3f;  // hundreds of arrows: keep them cheap
  arrow_shape_->addChild(complexity);
  const float shaft = kArrowLength - kArrowHeadLength;
  auto* to_shaft = new SoTranslation;
  to_shaft->translation.setValue(0, shaft / 2, 0);
  arrow_shape_->addChild(to_shaft);
  auto* cylinder = new SoCylinder;
  cylinder->radius = kArrowShaftRadius;
  cylinder->height = shaft;
  arrow_shape_->addChild(cylinder);
  auto* to_head = new SoTranslation;
  to_head->translation.setValue(0, (shaft + kArrowHeadLength) / 2, 0);
  arrow_shape_->addChild(to_head);
  auto* cone = new SoCone;
  cone->bottomRadius = kArrowHeadRadius;
  cone->height = kArrowHeadLength;
  arrow_shape_->addChild(cone);

  elitist_shape_ = new SoSeparator;
  elitist_shape_->ref();
  // Glowing, so that they read as red from any side, lit or not.
  SoMaterial* glowing = makeMaterial(plainLook({0.95f, 0.1f, 0.08f}));
  glowing->emissiveColor.setValue(0.75f, 0.05f, 0.03f);
  elitist_shape_->addChild(glowing);
  auto* larger = new SoScale;
  larger->scaleFactor.setValue(kElitistWidthScale, kElitistWidthScale, kElitistLengthScale);
  elitist_shape_->addChild(larger);
  elitist_shape_->addChild(arrow_shape_);
}

void GraspScene::buildOverlay() {
  // The label lives in screen space with its own camera, after the 3D content, and ignores
  // the depth buffer so that the object can never hide it.
  auto* sep = new SoSeparator;
  auto* camera = new SoOrthographicCamera;
  camera->viewportMapping = SoCamera::LEAVE_ALONE;  // x, y in [-1, 1] whatever the aspect
  camera->position.setValue(0, 0, 1);
  camera->nearDistance = 0.5f;
  camera->farDistance = 2.0f;
  camera->height = 2.0f;
  sep->addChild(camera);
  auto* depth = new SoDepthBuffer;
  depth->test = FALSE;
  depth->write = FALSE;
  sep->addChild(depth);
  auto* lighting = new SoLightModel;
  lighting->model = SoLightModel::BASE_COLOR;
  sep->addChild(lighting);
  label_colour_ = new SoBaseColor;
  label_colour_->rgb.setValue(0.05f, 0.05f, 0.1f);
  sep->addChild(label_colour_);
  label_font_ = new SoFont;
  label_font_->size = 16.0f;
  // Coin's built-in "defaultFont" has Latin-1 glyphs only; ε and ν need a real font.
  label_font_->name = "DejaVu Sans";
  sep->addChild(label_font_);
  auto* corner = new SoTranslation;
  corner->translation.setValue(-0.96f, 0.9f, 0.0f);
  sep->addChild(corner);
  label_ = new SoText2;
  sep->addChild(label_);
  label_switch_ = makeSwitch(sep, false);
  root_->addChild(label_switch_);
}

void GraspScene::setHand(const Eigen::Isometry3d& X_OH,
                         const std::vector<Eigen::Isometry3d>& X_HL) {
  if (X_HL.size() != link_transforms_.size())
    throw InvalidArgument("GraspScene::setHand: " + std::to_string(X_HL.size()) +
                          " link poses for a hand of " + std::to_string(link_transforms_.size()) +
                          " links");
  setPose(hand_transform_, X_OH);
  for (std::size_t i = 0; i < X_HL.size(); ++i) setPose(link_transforms_[i], X_HL[i]);
}

void GraspScene::setHandVisible(bool visible) {
  hand_switch_->whichChild = visible ? SO_SWITCH_ALL : SO_SWITCH_NONE;
}

void GraspScene::setHandColliding(bool colliding) {
  hand_colliding_ = colliding;
  for (std::size_t i = 0; i < link_materials_.size(); ++i) {
    MaterialLook look = link_looks_[i];
    if (colliding) look.diffuse = kCollidingRed;
    applyLook(link_materials_[i], look);
  }
}

void GraspScene::setPopulation(const std::vector<Eigen::Isometry3d>& approach_frames,
                               const std::vector<int>& elitists) {
  const std::set<int> red(elitists.begin(), elitists.end());
  clearPopulation();
  for (std::size_t i = 0; i < approach_frames.size(); ++i) {
    const bool elitist = red.count(static_cast<int>(i)) > 0;
    auto* arrow = new SoSeparator;
    auto* t = new SoTransform;
    setPose(t, approach_frames[i]);
    arrow->addChild(t);
    if (elitist) {
      arrow->addChild(elitist_shape_);
      elitists_->addChild(arrow);
    } else {
      arrow->addChild(arrow_blue_);
      arrow->addChild(arrow_shape_);
      population_->addChild(arrow);
    }
  }
}

void GraspScene::setPopulation(const SearchSpace& space, const PlanSnapshot& snapshot) {
  const auto dim = static_cast<std::size_t>(snapshot.dimension);
  if (dim != static_cast<std::size_t>(space.size()) ||
      snapshot.population.size() % std::max<std::size_t>(dim, 1) != 0)
    throw InvalidArgument("GraspScene::setPopulation: snapshot rows of " + std::to_string(dim) +
                          " values do not fit a search space of " + std::to_string(space.size()));
  std::vector<Eigen::Isometry3d> frames;
  frames.reserve(snapshot.population.size() / dim);
  for (std::size_t row = 0; row + dim <= snapshot.population.size(); row += dim)
    frames.push_back(space.approachPose(snapshot.population.data() + row));
  setPopulation(frames, snapshot.elitists);
}

void GraspScene::clearPopulation() {
  population_->removeAllChildren();
  elitists_->removeAllChildren();
}

void GraspScene::setPopulationVisible(bool visible) {
  population_switch_->whichChild = visible ? SO_SWITCH_ALL : SO_SWITCH_NONE;
}

void GraspScene::setContacts(const std::vector<GraspContact>& contacts) {
  contact_markers_->removeAllChildren();
  cones_->removeAllChildren();
  if (contacts.empty()) return;
  contact_markers_->addChild(makeMaterial(plainLook({1.0f, 0.78f, 0.05f})));
  cones_->addChild(makeMaterial(plainLook({1.0f, 0.55f, 0.1f}, 0.5f)));
  for (const GraspContact& c : contacts) {
    auto* marker = new SoSeparator;
    auto* at = new SoTranslation;
    at->translation.setValue(toSb(c.point_O));
    marker->addChild(at);
    auto* sphere = new SoSphere;
    sphere->radius = kContactRadius;
    marker->addChild(sphere);
    contact_markers_->addChild(marker);

    // normal_O points into the object; the cone opens the other way, apex at the contact.
    // Coin's cone has its apex at +height/2 along its +y, so +y goes along normal_O.
    const Eigen::Vector3d n = c.normal_O.normalized();
    auto* cone_sep = new SoSeparator;
    auto* t = new SoTransform;
    t->translation.setValue(toSb(Eigen::Vector3d(c.point_O - 0.5 * kFrictionConeHeight * n)));
    t->rotation.setValue(SbRotation(SbVec3f(0, 1, 0), toSb(n)));
    cone_sep->addChild(t);
    auto* cone = new SoCone;
    cone->parts = SoCone::SIDES;
    cone->height = static_cast<float>(kFrictionConeHeight);
    // tan(atan μ) = μ; a frictionless contact still gets a visible sliver.
    cone->bottomRadius = static_cast<float>(kFrictionConeHeight * std::max(c.mu, 0.02));
    cone_sep->addChild(cone);
    cones_->addChild(cone_sep);
  }
}

void GraspScene::setFrictionConesVisible(bool visible) {
  cones_switch_->whichChild = visible ? SO_SWITCH_ALL : SO_SWITCH_NONE;
}

void GraspScene::setVirtualContacts(const std::vector<Eigen::Vector3d>& points_O,
                                    const std::vector<Eigen::Vector3d>& normals_O) {
  if (points_O.size() != normals_O.size())
    throw InvalidArgument("GraspScene::setVirtualContacts: " + std::to_string(points_O.size()) +
                          " points but " + std::to_string(normals_O.size()) + " normals");
  virtual_contacts_->removeAllChildren();
  if (points_O.empty()) return;
  virtual_contacts_->addChild(makeMaterial(plainLook({0.1f, 0.75f, 0.25f})));
  for (std::size_t i = 0; i < points_O.size(); ++i) {
    const Eigen::Vector3d n = normals_O[i].normalized();
    auto* sep = new SoSeparator;
    auto* at = new SoTranslation;
    at->translation.setValue(toSb(points_O[i]));
    sep->addChild(at);
    auto* sphere = new SoSphere;
    sphere->radius = kVirtualContactRadius;
    sep->addChild(sphere);
    // A short stick along the outward normal shows which way the contact faces.
    auto* t = new SoTransform;
    t->translation.setValue(toSb(Eigen::Vector3d(0.5 * kVirtualNormalLength * n)));
    t->rotation.setValue(SbRotation(SbVec3f(0, 1, 0), toSb(n)));
    sep->addChild(t);
    auto* stick = new SoCylinder;
    stick->radius = 0.4f;
    stick->height = kVirtualNormalLength;
    sep->addChild(stick);
    virtual_contacts_->addChild(sep);
  }
}

void GraspScene::setVirtualContactsFromHand(const Eigen::Isometry3d& X_OH,
                                            const std::vector<Eigen::Isometry3d>& X_HL) {
  if (X_HL.size() != link_transforms_.size())
    throw InvalidArgument("GraspScene::setVirtualContactsFromHand: " + std::to_string(X_HL.size()) +
                          " link poses for a hand of " + std::to_string(link_transforms_.size()) +
                          " links");
  std::vector<Eigen::Vector3d> points, normals;
  for (const HandVirtualContact& c : hand_virtual_contacts_) {
    const Eigen::Isometry3d X_OL = X_OH * X_HL[static_cast<std::size_t>(c.link)];
    points.push_back(X_OL * c.p_L);
    normals.push_back(X_OL.linear() * c.n_L);
  }
  setVirtualContacts(points, normals);
}

void GraspScene::setVirtualContactsVisible(bool visible) {
  virtual_switch_->whichChild = visible ? SO_SWITCH_ALL : SO_SWITCH_NONE;
}

void GraspScene::setLabel(const std::string& utf8) {
  // One SoText2 string per line, since SoText2 does not break lines itself.
  label_->string.setNum(0);
  std::size_t start = 0;
  int line = 0;
  while (start <= utf8.size() && !utf8.empty()) {
    const std::size_t end = std::min(utf8.find('\n', start), utf8.size());
    label_->string.set1Value(line++, SbString(utf8.substr(start, end - start).c_str()));
    start = end + 1;
  }
  label_switch_->whichChild = utf8.empty() ? SO_SWITCH_NONE : SO_SWITCH_ALL;
}

void GraspScene::setLabelPixelSize(float pixels) {
  label_font_->size = pixels;
}

void GraspScene::setLabelColour(const Eigen::Vector3f& rgb) {
  label_colour_->rgb.setValue(rgb.x(), rgb.y(), rgb.z());
}

void GraspScene::setFinalGrasps(const std::vector<GhostGrasp>& grasps) {
  clearFinalGrasps();
  for (const GhostGrasp& g : grasps) {
    if (g.X_HL.size() != link_geometry_.size())
      throw InvalidArgument("GraspScene::setFinalGrasps: " + std::to_string(g.X_HL.size()) +
                            " link poses for a hand of " + std::to_string(link_geometry_.size()) +
                            " links");
    auto* ghost = new SoSeparator;
    auto* at = new SoTransform;
    setPose(at, g.X_OH);
    ghost->addChild(at);
    // Translucent, green when the grasp is in force closure, grey otherwise.
    // Faint: several of them surround the object, and the solid hand must stay the one that
    // reads first.
    ghost->addChild(makeMaterial(g.force_closure ? plainLook({0.3f, 0.9f, 0.4f}, 0.82f)
                                                 : plainLook({0.7f, 0.7f, 0.72f}, 0.88f)));
    for (std::size_t i = 0; i < link_geometry_.size(); ++i) {
      auto* link = new SoSeparator;
      auto* t = new SoTransform;
      setPose(t, g.X_HL[i]);
      link->addChild(t);
      link->addChild(link_geometry_[i]);
      ghost->addChild(link);
    }
    // The label at the palm, over everything, so it stays readable inside the object.
    auto* label = new SoAnnotation;
    label->addChild(lightless());
    // Light on the viewer's dark background and on the object alike, and opaque: a material,
    // not a base colour, so the ghost's transparency does not carry over to its text.
    label->addChild(makeMaterial(g.force_closure ? plainLook({0.55f, 1.0f, 0.55f})
                                                 : plainLook({0.85f, 0.85f, 0.85f})));
    auto* font = new SoFont;
    font->size = 14.0f;
    font->name = "DejaVu Sans";
    label->addChild(font);
    auto* text = new SoText2;
    text->string.setValue(g.label.c_str());
    label->addChild(text);
    ghost->addChild(label);
    final_grasps_->addChild(ghost);
  }
}

void GraspScene::clearFinalGrasps() {
  final_grasps_->removeAllChildren();
}

int GraspScene::finalGraspCount() const {
  return final_grasps_->getNumChildren();
}

std::vector<std::string> GraspScene::finalGraspLabels() const {
  std::vector<std::string> labels;
  for (int i = 0; i < final_grasps_->getNumChildren(); ++i) {
    const auto* ghost = static_cast<const SoSeparator*>(final_grasps_->getChild(i));
    const auto* label =
        static_cast<const SoSeparator*>(ghost->getChild(ghost->getNumChildren() - 1));
    const auto* text = static_cast<const SoText2*>(label->getChild(label->getNumChildren() - 1));
    labels.emplace_back(text->string[0].getString());
  }
  return labels;
}

int GraspScene::arrowCount() const {
  return population_->getNumChildren() + elitists_->getNumChildren();
}

int GraspScene::redArrowCount() const {
  return elitists_->getNumChildren();
}

// The first child of each group is its shared material, the rest are one node per item.
int GraspScene::contactMarkerCount() const {
  return std::max(0, contact_markers_->getNumChildren() - 1);
}

int GraspScene::frictionConeCount() const {
  return std::max(0, cones_->getNumChildren() - 1);
}

int GraspScene::virtualContactCount() const {
  return std::max(0, virtual_contacts_->getNumChildren() - 1);
}

bool GraspScene::populationVisible() const {
  return isOn(population_switch_);
}
bool GraspScene::frictionConesVisible() const {
  return isOn(cones_switch_);
}
bool GraspScene::virtualContactsVisible() const {
  return isOn(virtual_switch_);
}

std::string GraspScene::label() const {
  if (!isOn(label_switch_)) return {};
  std::string s;
  for (int i = 0; i < label_->string.getNum(); ++i)
    s += (i ? "\n" : "") + std::string(label_->string[i].getString());
  return s;
}

}  // namespace evograsp::render
