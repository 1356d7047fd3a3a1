#pragma once

// The hand as URDF and MJCF describe it: a tree of frames joined by joints that turn about or
// slide along their frame's z axis, and meshes fixed in those frames. Shared by their writers.
#include <Eigen/Geometry>
#include <string>
#include <vector>

#include "core/io/HandSidecar.h"
#include "core/model/HandModel.h"

namespace evograsp::io {

struct ExportFrame {
  std::string name;  // the link's name, or "<chain>_f<joint>" for a frame without a link
  int link = -1;     // the HandModel link fixed in this frame; -1 for none
  double mass_g = 1.0;
};

// child = parent · origin · motion(axis_sign·z, q). A joint that drives a DOF has q = the DOF
// value; another has q = multiplier · q_driver. Units inside: rad and mm.
struct ExportJoint {
  std::string name;
  int parent = 0, child = 0;  // frame indices
  Eigen::Isometry3d origin = Eigen::Isometry3d::Identity();
  bool prismatic = false;
  double axis_sign = 1.0;
  double lower = 0.0, upper = 0.0;  // limits on q
  int driver = -1;                  // index of the driving joint; -1 when this one drives
  double multiplier = 1.0;
  int dof = -1;            // the DOF a driving joint drives
  double dof_scale = 1.0;  // a driving joint's q = dof_scale · DOF
  double effort = 0.0;
};

struct ExportModel {
  std::string name;
  std::vector<ExportFrame> frames;   // frames[0] is the palm
  std::vector<ExportJoint> joints;   // each joint's parent comes before its child
  std::vector<TriangleMesh> meshes;  // per frame, in the frame; empty for frames without links
  HandSidecar sidecar;               // paths relative to the export folder
  std::vector<VirtualContact> virtual_contacts;  // in the exported link frames
  std::vector<std::string> warnings;
};

// The export description of `hand`, its sidecar's file names given.
ExportModel exportModel(const HandModel& hand);

// Rotation taking z to axis_sign·z, as the URDF and MJCF loaders turn a link's frame.
Eigen::Matrix3d axisTurn(double axis_sign);

// Where frame f's mesh is written, relative to the folder; empty for a frame without a mesh.
std::string meshFileOf(const ExportModel& model, std::size_t f);

// What a simulation adds to the hand's MJCF, each piece MJCF text placed where its name says.
struct MjcfScene {
  std::string head;                                // after <compiler>: <option>, <default>, <size>
  std::string assets;                              // inside <asset>
  std::string palm_attributes;                     // on the palm's <body>, e.g. ` mocap="true"`
  std::vector<std::string> frame_geoms;            // per frame: its geoms, instead of its mesh geom
  std::string hinge_attributes, slide_attributes;  // on each joint of that type
  std::string world;                               // inside <worldbody>, after the hand
  std::string tail;                                // before </mujoco>: <actuator>, <sensor>
};

// The main files' text (metres, radians), meshes named by meshFileOf.
std::string urdfText(const ExportModel& model);
std::string mjcfText(const ExportModel& model, const MjcfScene& scene = {});

}  // namespace evograsp::io
