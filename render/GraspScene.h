#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <string>
#include <vector>

#include "core/grasp/GraspContact.h"
#include "core/model/HandModel.h"
#include "core/model/ObjectModel.h"
#include "core/planners/PlanTypes.h"
#include "core/search/SearchSpace.h"

class SoMaterial;
class SoSeparator;
class SoSwitch;
class SoBaseColor;
class SoFont;
class SoGroup;
class SoText2;
class SoTransform;

namespace evograsp::render {

// Display colour of a GraspIt! material name ("wood", "glass", ...); unknown names get neutral
// grey. Transparency is 0 (opaque) to 1 (invisible).
struct MaterialLook {
  Eigen::Vector3f diffuse;
  Eigen::Vector3f specular;
  float shininess = 0.2f;
  float transparency = 0.0f;
};
MaterialLook materialLook(const std::string& material_name);

// One Coin scene of a grasping problem, everything in the object frame (mm): the object, the
// hand, the GA population as arrows (thesis Fig. 4.8), the final grasp's contacts and friction
// cones, virtual contacts and a text label. A view provider in FreeCAD's sense: it owns its
// nodes and is updated by value from core data; it never reads core state on its own.
//
// Layers are separators named "object", "hand", "final_grasps", "population", "elitists",
// "contact_markers",
// "friction_cones" and "virtual_contacts", so tools and tests can find them with SoSearchAction.
// The label overlay carries its own camera: a viewer that adopts the first camera it finds
// should be given content(), not root().
//
// Coin nodes are not thread-safe: build and update a scene on one thread (the GUI thread, or
// the CLI's only thread). Not copyable; the root stays referenced until destruction.
// A final grasp drawn beside the solid hand: translucent, with its quality label at the palm.
struct GhostGrasp {
  Eigen::Isometry3d X_OH = Eigen::Isometry3d::Identity();
  std::vector<Eigen::Isometry3d> X_HL;  // the closed posture, one pose per link
  std::string label;                    // "ε 0.203  ν 0.189"
  bool force_closure = false;           // green; grey otherwise
};

class GraspScene {
 public:
  GraspScene(const HandModel& hand, const ObjectModel& object);
  ~GraspScene();
  GraspScene(const GraspScene&) = delete;
  GraspScene& operator=(const GraspScene&) = delete;

  // Everything, including the label overlay. Hand it to a viewer or to renderToPng.
  SoSeparator* root() const { return root_; }
  // The 3D content only (no overlay).
  SoSeparator* content() const { return content_; }
  // What a camera should frame: the object, the hand and the final grasps, without the
  // population, whose early generations spread far from the object.
  SoGroup* framing() const { return framing_; }

  // The palm in the object frame and every link in the hand frame (HandState::X_HL). Throws
  // InvalidArgument when X_HL does not have one pose per link.
  void setHand(const Eigen::Isometry3d& X_OH, const std::vector<Eigen::Isometry3d>& X_HL);
  void setHandVisible(bool visible);
  // Colliding hands are drawn red, as GraspIt! does, until cleared.
  void setHandColliding(bool colliding);
  bool handColliding() const { return hand_colliding_; }

  // One arrow per approach frame (base at its origin, along its +z); indices listed in
  // `elitists` are drawn red, larger and over everything else (the "elitists" annotation).
  // Indices outside the population are ignored.
  void setPopulation(const std::vector<Eigen::Isometry3d>& approach_frames,
                     const std::vector<int>& elitists);
  // The same from a planner snapshot, through the space's approach-pose mapping.
  void setPopulation(const SearchSpace& space, const PlanSnapshot& snapshot);
  void clearPopulation();
  void setPopulationVisible(bool visible);

  // Final grasps as translucent hands in the "final_grasps" layer, each labelled at its palm;
  // replaces those shown before. Throws InvalidArgument when X_HL does not fit the hand.
  void setFinalGrasps(const std::vector<GhostGrasp>& grasps);
  void clearFinalGrasps();
  int finalGraspCount() const;
  std::vector<std::string> finalGraspLabels() const;

  // Contact markers, each with a friction cone of half-angle atan(μ) opening out of the object.
  void setContacts(const std::vector<GraspContact>& contacts);
  void clearContacts() { setContacts({}); }
  void setFrictionConesVisible(bool visible);

  // Points and outward normals of the hand's virtual contacts, already in the object frame.
  void setVirtualContacts(const std::vector<Eigen::Vector3d>& points_O,
                          const std::vector<Eigen::Vector3d>& normals_O);
  // The hand's own virtual contacts at a placement (X_OH, X_HL as for setHand).
  void setVirtualContactsFromHand(const Eigen::Isometry3d& X_OH,
                                  const std::vector<Eigen::Isometry3d>& X_HL);
  void setVirtualContactsVisible(bool visible);

  // Shown in the top-left corner; empty hides it.
  void setLabel(const std::string& utf8);
  // Text height in pixels of the final image's render target (scale it with supersampling).
  void setLabelPixelSize(float pixels);
  // Dark by default, for the offscreen renderer's light background.
  void setLabelColour(const Eigen::Vector3f& rgb);

  // What the graph holds, for tests and status lines.
  int arrowCount() const;
  int redArrowCount() const;
  int contactMarkerCount() const;
  int frictionConeCount() const;
  int virtualContactCount() const;
  int linkCount() const { return static_cast<int>(link_transforms_.size()); }
  bool populationVisible() const;
  bool frictionConesVisible() const;
  bool virtualContactsVisible() const;
  std::string label() const;

 private:
  void buildObject(const ObjectModel& object);
  void buildHand(const HandModel& hand);
  void buildArrowShapes();
  void buildOverlay();

  SoSeparator* root_ = nullptr;
  SoSeparator* content_ = nullptr;
  SoGroup* framing_ = nullptr;  // not in the graph: references into content_

  SoSwitch* hand_switch_ = nullptr;
  SoTransform* hand_transform_ = nullptr;
  std::vector<SoTransform*> link_transforms_;
  std::vector<SoMaterial*> link_materials_;
  std::vector<MaterialLook> link_looks_;
  std::vector<SoSeparator*> link_geometry_;  // shared by the hand and its ghost copies
  SoSeparator* final_grasps_ = nullptr;
  bool hand_colliding_ = false;

  SoSwitch* population_switch_ = nullptr;
  SoSeparator* population_ = nullptr;
  SoSeparator* arrow_shape_ = nullptr;  // shared by every arrow (a DAG, not copies)
  SoMaterial* arrow_blue_ = nullptr;
  SoSeparator* elitist_shape_ = nullptr;  // glowing red, enlarged arrow_shape_
  SoSeparator* elitists_ = nullptr;       // an SoAnnotation after population_

  SoSeparator* contact_markers_ = nullptr;
  SoSwitch* cones_switch_ = nullptr;
  SoSeparator* cones_ = nullptr;

  SoSwitch* virtual_switch_ = nullptr;
  SoSeparator* virtual_contacts_ = nullptr;

  SoSwitch* label_switch_ = nullptr;
  SoFont* label_font_ = nullptr;
  SoBaseColor* label_colour_ = nullptr;
  SoText2* label_ = nullptr;

  struct HandVirtualContact {
    int link;
    Eigen::Vector3d p_L, n_L;
  };
  std::vector<HandVirtualContact> hand_virtual_contacts_;
};

}  // namespace evograsp::render
