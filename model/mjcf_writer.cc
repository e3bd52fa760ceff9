#include "model/mjcf_writer.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <functional>
#include <map>
#include <memory>
#include <set>
#include <sstream>
#include <stdexcept>

#include <Eigen/Geometry>
#include <mujoco/mujoco.h>
#include <tinyxml2.h>
#include <urdf_parser/urdf_parser.h>

#include "model/urdf_pose.h"

namespace wbc::model {
namespace {

// URDF has no capsule; a capsule is written as a cylinder plus a sphere of
// the same radius on each end cap (COMAN's model/coman/coman.urdf). Such
// triplets are written back as one MuJoCo capsule: the same solid, and a
// third of the geoms for the collision detection.
enum class CapsulePart { kNone, kBody, kCap };

std::vector<CapsulePart> FindCapsules(const urdf::Link& link) {
  const auto& geoms = link.collision_array;
  std::vector<CapsulePart> part(geoms.size(), CapsulePart::kNone);
  auto is = [&](size_t i, int type) {
    return geoms[i] && geoms[i]->geometry && geoms[i]->geometry->type == type;
  };
  for (size_t i = 0; i < geoms.size(); ++i) {
    if (!is(i, urdf::Geometry::CYLINDER)) continue;
    const auto& cy = static_cast<const urdf::Cylinder&>(*geoms[i]->geometry);
    const Eigen::Isometry3d X = ToIsometry(geoms[i]->origin);
    const Eigen::Vector3d ends[2] = {X * Eigen::Vector3d(0, 0, cy.length / 2.0),
                                     X * Eigen::Vector3d(0, 0, -cy.length / 2.0)};
    size_t caps[2];
    int found = 0;
    for (int e = 0; e < 2; ++e) {
      for (size_t k = 0; k < geoms.size(); ++k) {
        if (k == i || part[k] != CapsulePart::kNone || !is(k, urdf::Geometry::SPHERE)) continue;
        if (found == 1 && caps[0] == k) continue;
        const double r = static_cast<const urdf::Sphere&>(*geoms[k]->geometry).radius;
        const Eigen::Vector3d c = ToIsometry(geoms[k]->origin).translation();
        if (std::abs(r - cy.radius) <= 1e-9 * cy.radius && (c - ends[e]).norm() <= 1e-6) {
          caps[found++] = k;
          break;
        }
      }
    }
    if (found != 2) continue;
    part[i] = CapsulePart::kBody;
    part[caps[0]] = part[caps[1]] = CapsulePart::kCap;
  }
  return part;
}

// Shortest decimal that reads back to the same double (15..17 digits).
std::string Num(double v) {
  if (v == 0.0) return "0";  // also turns -0 into 0
  char buf[40];
  for (int digits = 15; digits <= 17; ++digits) {
    std::snprintf(buf, sizeof(buf), "%.*g", digits, v);
    if (std::strtod(buf, nullptr) == v) break;
  }
  return buf;
}

std::string Vec(const Eigen::Vector3d& v) { return Num(v.x()) + " " + Num(v.y()) + " " + Num(v.z()); }

std::string Quat(const Eigen::Quaterniond& q_in) {
  Eigen::Quaterniond q = q_in.normalized();
  if (q.w() < 0) q.coeffs() = -q.coeffs();
  return Num(q.w()) + " " + Num(q.x()) + " " + Num(q.y()) + " " + Num(q.z());
}

// pos="..." quat="..." attributes, omitted when zero / identity.
std::string PoseAttrs(const Eigen::Isometry3d& X) {
  std::string s;
  const Eigen::Vector3d p = X.translation();
  if (p.norm() != 0.0) s += " pos=\"" + Vec(p) + "\"";
  const Eigen::Quaterniond q(X.linear());
  if (!X.linear().isIdentity(0.0)) s += " quat=\"" + Quat(q) + "\"";
  return s;
}

Eigen::Isometry3d FramePose(const NamedFrame& f) {
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.linear() = Eigen::Quaterniond(f.quat_BF[0], f.quat_BF[1], f.quat_BF[2], f.quat_BF[3])
                   .normalized()
                   .toRotationMatrix();
  X.translation() = Eigen::Vector3d(f.p_BF[0], f.p_BF[1], f.p_BF[2]);
  return X;
}

std::string XmlEscape(const std::string& s) {
  std::string out;
  for (char c : s) {
    switch (c) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      default: out += c;
    }
  }
  return out;
}

// An XML comment must not contain "--".
std::string CommentSafe(std::string s) {
  for (size_t i = s.find("--"); i != std::string::npos; i = s.find("--")) s.replace(i, 2, "- -");
  return s;
}

struct Geom {
  std::string xml;  // one <geom .../> without indentation
};

class Writer {
 public:
  Writer(const RobotDescription& d, const MjcfOptions& o, std::vector<std::string>* warnings)
      : d_(d), o_(o), warnings_(warnings) {
    urdf_ = urdf::parseURDFFile(d.urdf_path);
    if (!urdf_) throw std::runtime_error("URDF '" + d.urdf_path + "': urdfdom could not parse it");
    for (const auto& f : d.frames) frame_[f.name] = f;
    tinyxml2::XMLDocument doc;
    doc.LoadFile(d.urdf_path.c_str());
    for (const auto* e = doc.FirstChildElement("robot")->FirstChildElement("joint"); e != nullptr;
         e = e->NextSiblingElement("joint")) {
      if (e->Attribute("name") != nullptr) joint_order_.emplace_back(e->Attribute("name"));
    }
    for (const auto* e = doc.FirstChildElement("robot")->FirstChildElement("link"); e != nullptr;
         e = e->NextSiblingElement("link")) {
      if (e->Attribute("name") != nullptr) link_order_.emplace_back(e->Attribute("name"));
    }
    Plan();
  }

  // keyframe_qpos empty: no keyframe.
  std::string Write(const std::vector<double>& keyframe_qpos, int nu) const {
    std::ostringstream x;
    x << "<!-- Generated by wbc-urdf2mjcf from URDF " << CommentSafe(Display(o_.urdf_display, d_.urdf_path));
    if (!d_.srdf_path.empty()) x << " and SRDF " << CommentSafe(Display(o_.srdf_display, d_.srdf_path));
    x << (o_.scene ? ", with a scene (floor, light, keyframe '" + CommentSafe(o_.home_state) + "')" : "")
      << ", timestep " << Num(o_.timestep_s) << " s.\n"
      << "     Do not edit: change the URDF/SRDF and regenerate (wbc-urdf2mjcf, or the build target wbc_mjcf). -->\n";
    x << "<mujoco model=\"" << XmlEscape(d_.name) << "\">\n";
    x << "  <compiler angle=\"radian\" autolimits=\"true\" inertiafromgeom=\"false\"/>\n";
    x << "  <option timestep=\"" << Num(o_.timestep_s) << "\"/>\n";
    x << "  <default>\n"
      << "    <default class=\"robot\">\n"
      << "      <geom condim=\"3\" friction=\"1 0.005 0.0001\" solref=\"" << Num(o_.contact_timeconst_s)
      << " 1\" contype=\"1\" conaffinity=\"1\" rgba=\"0.6 0.6 0.65 1\"/>\n"
      << "      <site size=\"0.005\" group=\"3\" rgba=\"1 0.3 0.3 1\"/>\n"
      << "    </default>\n"
      << "  </default>\n";
    if (o_.scene) {
      // A light sky, a soft headlight and the floor a 10 cm grid, for
      // judging motion in a picture.
      x << "  <visual>\n"
        << "    <headlight ambient=\"0.4 0.4 0.4\" diffuse=\"0.5 0.5 0.5\" specular=\"0.1 0.1 0.1\"/>\n"
        << "  </visual>\n";
      x << "  <asset>\n"
        << "    <texture name=\"sky\" type=\"skybox\" builtin=\"gradient\" rgb1=\"0.93 0.95 0.98\" rgb2=\"0.75 0.8 0.88\""
           " width=\"256\" height=\"1536\"/>\n"
        << "    <texture name=\"grid\" type=\"2d\" builtin=\"checker\" rgb1=\"0.86 0.86 0.86\" rgb2=\"0.78 0.78 0.8\""
           " width=\"512\" height=\"512\" mark=\"edge\" markrgb=\"0.55 0.55 0.6\"/>\n"
        << "    <material name=\"grid\" texture=\"grid\" texrepeat=\"10 10\" texuniform=\"true\" reflectance=\"0.05\"/>\n"
        << "  </asset>\n";
    }
    x << "  <worldbody>\n";
    if (o_.scene) {
      x << "    <light name=\"sun\" pos=\"0 0 3\" dir=\"0 0 -1\" directional=\"true\"/>\n";
      x << "    <geom name=\"floor\" type=\"plane\" size=\"10 10 0.1\" condim=\"3\" friction=\""
        << Num(o_.floor_friction) << " 0.005 0.0001\" solref=\"" << Num(o_.contact_timeconst_s) << " 1\" material=\"grid\"/>\n";
    }
    WriteBody(x, d_.root_link, 2);
    x << "  </worldbody>\n";
    if (!excludes_.empty() || !default_excludes_.empty()) {
      x << "  <contact>\n";
      for (const auto& e : excludes_) {
        x << "    <exclude body1=\"" << XmlEscape(e.first) << "\" body2=\"" << XmlEscape(e.second) << "\"/>\n";
      }
      if (!default_excludes_.empty()) {
        x << "    <!-- Not in the SRDF filter, but overlapping at the zero or home pose: -->\n";
      }
      for (const auto& e : default_excludes_) {
        x << "    <exclude body1=\"" << XmlEscape(e.first) << "\" body2=\"" << XmlEscape(e.second) << "\"/>\n";
      }
      x << "  </contact>\n";
    }
    if (!d_.joints.empty()) {
      x << "  <actuator>\n";
      for (const auto& j : d_.joints) {
        x << "    <motor name=\"" << XmlEscape(j.name) << "\" joint=\"" << XmlEscape(j.name) << "\" gear=\"1\"";
        if (j.limits.effort > 0.0) {
          const std::string r = Num(-j.limits.effort) + " " + Num(j.limits.effort);
          x << " ctrllimited=\"true\" ctrlrange=\"" << r << "\" forcelimited=\"true\" forcerange=\"" << r << "\"";
        }
        x << "/>\n";
      }
      x << "  </actuator>\n";
    }
    const bool imu = frame_.count(o_.imu_frame) != 0;
    if (!d_.force_torque_frames.empty() || imu) {
      x << "  <sensor>\n";
      for (const auto& f : d_.force_torque_frames) {
        const std::string n = XmlEscape(f);
        x << "    <force name=\"" << n << "_force\" site=\"" << n << "\"/>\n";
        x << "    <torque name=\"" << n << "_torque\" site=\"" << n << "\"/>\n";
      }
      if (imu) {
        const std::string n = XmlEscape(o_.imu_frame);
        x << "    <gyro name=\"" << n << "_gyro\" site=\"" << n << "\"/>\n";
        x << "    <accelerometer name=\"" << n << "_accelerometer\" site=\"" << n << "\"/>\n";
        x << "    <framequat name=\"" << n << "_quat\" objtype=\"site\" objname=\"" << n << "\"/>\n";
      }
      x << "  </sensor>\n";
    }
    if (!keyframe_qpos.empty()) {
      x << "  <keyframe>\n    <key name=\"" << XmlEscape(o_.home_state) << "\" qpos=\"";
      for (size_t i = 0; i < keyframe_qpos.size(); ++i) x << (i ? " " : "") << Num(keyframe_qpos[i]);
      x << "\"";
      if (nu > 0) {
        x << " ctrl=\"";
        for (int i = 0; i < nu; ++i) x << (i ? " " : "") << "0";
        x << "\"";
      }
      x << "/>\n  </keyframe>\n";
    }
    x << "</mujoco>\n";
    return x.str();
  }

  // Adds exclusions (body name pairs) for bodies found overlapping.
  void AddDefaultExcludes(const std::vector<std::pair<std::string, std::string>>& pairs) {
    default_excludes_.insert(default_excludes_.end(), pairs.begin(), pairs.end());
  }
  std::string free_joint_name() const { return free_joint_; }
  Eigen::Vector3d root_position() const { return X_W_root_.translation(); }

 private:
  static std::string Display(const std::string& shown, const std::string& path) {
    return shown.empty() ? path : shown;
  }

  void Warn(const std::string& w) const {
    if (warnings_ != nullptr) warnings_->push_back(w);
  }

  // A link's body part: the smallest SRDF group holding the actuated joint
  // nearest above the link (a chain: an arm, a leg, the torso), and that
  // joint; "" for links above every joint (the base).
  std::pair<std::string, std::string> PartOf(const std::string& link) const {
    std::string joint;
    for (urdf::LinkConstSharedPtr l = urdf_->getLink(link); l && joint.empty(); l = l->getParent()) {
      if (!l->parent_joint) continue;
      for (const auto& j : d_.joints)
        if (j.name == l->parent_joint->name) joint = j.name;
    }
    std::string part;
    for (const auto& [group, joints] : d_.groups) {
      if (joint.empty() || std::find(joints.begin(), joints.end(), joint) == joints.end()) continue;
      if (part.empty() || joints.size() < d_.groups.at(part).size()) part = group;
    }
    return {part, joint};
  }

  // The colour of a link's geoms: each body part its own (in the parts'
  // sorted order), its tip links (moved by the part's last joint: a hand, a
  // foot) darker, the base grey. Visual only: contacts and inertia do not
  // read it.
  std::string PartRgba(const std::string& link) const {
    static const double kPalette[][3] = {{0.30, 0.50, 0.80}, {0.20, 0.38, 0.65}, {0.80, 0.40, 0.30},
                                         {0.65, 0.30, 0.22}, {0.72, 0.72, 0.74}, {0.45, 0.65, 0.35},
                                         {0.75, 0.65, 0.30}, {0.55, 0.40, 0.70}};
    const auto [part, joint] = PartOf(link);
    if (part.empty()) return "0.55 0.55 0.58 1";
    std::set<std::string> parts;
    for (const auto& l : link_order_) parts.insert(PartOf(l).first);
    parts.erase("");
    const auto index = std::distance(parts.begin(), parts.find(part));
    const double* rgb = kPalette[index % (sizeof(kPalette) / sizeof(kPalette[0]))];
    const double shade = d_.groups.at(part).back() == joint ? 0.6 : 1.0;
    return Num(rgb[0] * shade) + " " + Num(rgb[1] * shade) + " " + Num(rgb[2] * shade) + " 1";
  }

  bool IsBody(const std::string& link) const {
    auto it = frame_.find(link);
    return it != frame_.end() && it->second.body_link == link;
  }

  void Plan() {
    // Root pose and free joint.
    urdf::LinkConstSharedPtr root = urdf_->getLink(d_.root_link);
    X_W_root_ = Eigen::Isometry3d::Identity();
    if (root->parent_joint) {  // "world" -> root
      X_W_root_ = ToIsometry(root->parent_joint->parent_to_joint_origin_transform);
      if (root->parent_joint->type == urdf::Joint::FLOATING) free_joint_ = root->parent_joint->name;
    }
    if (d_.floating_base && free_joint_.empty()) free_joint_ = "reference";

    // Body children in URDF joint document order, and each body's pose in its parent body.
    for (const auto& jn : joint_order_) {
      urdf::JointConstSharedPtr j = urdf_->getJoint(jn);
      if (!j || !IsBody(j->child_link_name) || j->child_link_name == d_.root_link) continue;
      const NamedFrame& parent = frame_.at(j->parent_link_name);
      children_[parent.body_link].push_back(j->child_link_name);
      X_parent_body_[j->child_link_name] = FramePose(parent) * ToIsometry(j->parent_to_joint_origin_transform);
      if (j->type != urdf::Joint::FIXED && j->type != urdf::Joint::REVOLUTE &&
          j->type != urdf::Joint::CONTINUOUS && j->type != urdf::Joint::PRISMATIC) {
        throw std::runtime_error("URDF '" + d_.urdf_path + "': joint '" + jn +
                                 "' has a type MuJoCo bodies cannot take here (only fixed, revolute, "
                                 "continuous, prismatic below the root)");
      }
    }

    // F/T bodies created by the rule take over their parent body's geoms.
    for (const auto& f : d_.force_torque_frames) {
      urdf::LinkConstSharedPtr l = urdf_->getLink(f);
      const bool massless = !l->inertial || l->inertial->mass <= 0.0;
      if (!IsBody(f) || !massless || !l->parent_joint || l->parent_joint->type != urdf::Joint::FIXED) continue;
      const std::string parent_body = frame_.at(l->parent_joint->parent_link_name).body_link;
      if (geom_owner_.count(parent_body) != 0) {
        Warn("link '" + parent_body + "' holds two force/torque frames off its origin; its geoms go to '" +
             geom_owner_[parent_body] + "' only, so '" + f + "' measures its own subtree only");
        continue;
      }
      geom_owner_[parent_body] = f;
    }

    // Geoms, in link document order.
    for (const auto& ln : link_order_) {
      urdf::LinkConstSharedPtr l = urdf_->getLink(ln);
      auto fit = frame_.find(ln);
      if (!l || fit == frame_.end()) continue;
      std::string body = fit->second.body_link;
      Eigen::Isometry3d X_BL = FramePose(fit->second);
      auto owner = geom_owner_.find(body);
      if (owner != geom_owner_.end()) {
        X_BL = X_parent_body_.at(owner->second).inverse() * X_BL;
        body = owner->second;
      }
      const std::vector<CapsulePart> capsule = FindCapsules(*l);
      int index = 0;
      for (size_t ci = 0; ci < l->collision_array.size(); ++ci) {
        const auto& c = l->collision_array[ci];
        if (!c || !c->geometry) continue;
        if (capsule[ci] == CapsulePart::kCap) {  // written with its cylinder
          ++index;
          continue;
        }
        const Eigen::Isometry3d X_BG = X_BL * ToIsometry(c->origin);
        std::string type, size;
        switch (c->geometry->type) {
          case urdf::Geometry::BOX: {
            const auto& b = static_cast<const urdf::Box&>(*c->geometry);
            type = "box";
            size = Vec(Eigen::Vector3d(b.dim.x, b.dim.y, b.dim.z) / 2.0);
            break;
          }
          case urdf::Geometry::SPHERE: {
            type = "sphere";
            size = Num(static_cast<const urdf::Sphere&>(*c->geometry).radius);
            break;
          }
          case urdf::Geometry::CYLINDER: {
            const auto& cy = static_cast<const urdf::Cylinder&>(*c->geometry);
            type = capsule[ci] == CapsulePart::kBody ? "capsule" : "cylinder";
            size = Num(cy.radius) + " " + Num(cy.length / 2.0);
            break;
          }
          default:
            Warn("link '" + ln + "': collision geometry " + std::to_string(index) +
                 " is a mesh (or unknown); skipped: use box, sphere or cylinder primitives");
            ++index;
            continue;
        }
        geoms_[body].push_back("<geom name=\"" + XmlEscape(ln) + "_collision" + std::to_string(index) +
                               "\" type=\"" + type + "\" size=\"" + size + "\"" + PoseAttrs(X_BG) +
                               " rgba=\"" + PartRgba(ln) + "\"/>");
        ++index;
      }
    }

    // Self-collision filter.
    auto collision_body = [this](const std::string& link) {
      std::string b = frame_.at(link).body_link;
      auto owner = geom_owner_.find(b);
      return owner == geom_owner_.end() ? b : owner->second;
    };
    std::set<std::pair<std::string, std::string>> seen;
    auto exclude = [&](const std::string& la, const std::string& lb) {
      if (frame_.count(la) == 0 || frame_.count(lb) == 0) return;
      std::string a = collision_body(la), b = collision_body(lb);
      if (a == b || geoms_.count(a) == 0 || geoms_.count(b) == 0) return;
      if (b < a) std::swap(a, b);
      if (seen.insert({a, b}).second) excludes_.emplace_back(a, b);
    };
    for (const auto& p : d_.disabled_collisions) exclude(p.first, p.second);
    for (const auto& jn : joint_order_) {
      urdf::JointConstSharedPtr j = urdf_->getJoint(jn);
      if (j) exclude(j->parent_link_name, j->child_link_name);
    }

    // Sites at every frame, in link document order.
    for (const auto& f : d_.frames) {
      sites_[f.body_link].push_back("<site name=\"" + XmlEscape(f.name) + "\"" + PoseAttrs(FramePose(f)) + "/>");
    }
  }

  void WriteBody(std::ostringstream& x, const std::string& link, int depth) const {
    const std::string ind(2 * static_cast<size_t>(depth), ' ');
    urdf::LinkConstSharedPtr l = urdf_->getLink(link);
    const bool root = link == d_.root_link;
    const Eigen::Isometry3d X = root ? X_W_root_ : X_parent_body_.at(link);
    x << ind << "<body name=\"" << XmlEscape(link) << "\"" << PoseAttrs(X) << (root ? " childclass=\"robot\"" : "")
      << ">\n";
    const std::string in2 = ind + "  ";
    const bool moving = !root && l->parent_joint && l->parent_joint->type != urdf::Joint::FIXED;
    const double mass = l->inertial ? l->inertial->mass : 0.0;
    if ((moving || (root && d_.floating_base)) && mass <= 0.0) {
      throw std::runtime_error("URDF '" + d_.urdf_path + "': link '" + link +
                               "' moves (it has a joint) but has no mass; MuJoCo needs mass and inertia on "
                               "every moving body: add an <inertial> to it");
    }
    if (root && d_.floating_base) x << in2 << "<freejoint name=\"" << XmlEscape(free_joint_) << "\"/>\n";
    if (mass > 0.0) {
      const urdf::Inertial& in = *l->inertial;
      Eigen::Matrix3d I;
      I << in.ixx, in.ixy, in.ixz, in.ixy, in.iyy, in.iyz, in.ixz, in.iyz, in.izz;
      const Eigen::Isometry3d X_LI = ToIsometry(in.origin);
      const Eigen::Matrix3d I_B = X_LI.linear() * I * X_LI.linear().transpose();
      x << in2 << "<inertial pos=\"" << Vec(X_LI.translation()) << "\" mass=\"" << Num(mass)
        << "\" fullinertia=\"" << Num(I_B(0, 0)) << " " << Num(I_B(1, 1)) << " " << Num(I_B(2, 2)) << " "
        << Num(I_B(0, 1)) << " " << Num(I_B(0, 2)) << " " << Num(I_B(1, 2)) << "\"/>\n";
    }
    if (moving) {
      const urdf::Joint& j = *l->parent_joint;
      const ActuatedJoint& aj = d_.joints.at(d_.JointIndex(j.name));
      x << in2 << "<joint name=\"" << XmlEscape(j.name) << "\" type=\""
        << (j.type == urdf::Joint::PRISMATIC ? "slide" : "hinge") << "\" axis=\""
        << Vec(Eigen::Vector3d(j.axis.x, j.axis.y, j.axis.z)) << "\"";
      if (j.type == urdf::Joint::CONTINUOUS) {
        x << " limited=\"false\"";
      } else {
        x << " range=\"" << Num(aj.limits.lower) << " " << Num(aj.limits.upper) << "\"";
      }
      if (aj.limits.damping != 0.0) x << " damping=\"" << Num(aj.limits.damping) << "\"";
      x << "/>\n";
    }
    for (const char* kind : {"geoms", "sites"}) {
      const auto& table = std::strcmp(kind, "geoms") == 0 ? geoms_ : sites_;
      auto it = table.find(link);
      if (it == table.end()) continue;
      for (const auto& g : it->second) x << in2 << g << "\n";
    }
    auto ch = children_.find(link);
    if (ch != children_.end()) {
      for (const auto& c : ch->second) WriteBody(x, c, depth + 1);
    }
    x << ind << "</body>\n";
  }

  const RobotDescription& d_;
  const MjcfOptions& o_;
  std::vector<std::string>* warnings_;
  urdf::ModelInterfaceSharedPtr urdf_;
  std::map<std::string, NamedFrame> frame_;
  std::vector<std::string> joint_order_, link_order_;
  std::string free_joint_;
  Eigen::Isometry3d X_W_root_ = Eigen::Isometry3d::Identity();
  std::map<std::string, std::vector<std::string>> children_;      // body -> child bodies
  std::map<std::string, Eigen::Isometry3d> X_parent_body_;        // body -> pose in parent body
  std::map<std::string, std::string> geom_owner_;                 // body -> F/T body carrying its geoms
  std::map<std::string, std::vector<std::string>> geoms_, sites_;  // body -> elements
  std::vector<std::pair<std::string, std::string>> excludes_;
  std::vector<std::pair<std::string, std::string>> default_excludes_;
};

// Lowest z of a geom (box, sphere, cylinder, capsule) at its current pose.
double LowestPoint(const mjModel* m, const mjData* d, int g) {
  const mjtNum* R = d->geom_xmat + 9 * g;  // row-major; row 2 = world z of the local axes
  const mjtNum* s = m->geom_size + 3 * g;
  const double z = d->geom_xpos[3 * g + 2];
  const double rz = std::fabs(R[8]);
  const double rxy = std::sqrt(std::max(0.0, 1.0 - R[8] * R[8]));
  switch (m->geom_type[g]) {
    case mjGEOM_SPHERE: return z - s[0];
    case mjGEOM_CAPSULE: return z - rz * s[1] - s[0];
    case mjGEOM_CYLINDER: return z - rz * s[1] - rxy * s[0];
    case mjGEOM_BOX: return z - std::fabs(R[6]) * s[0] - std::fabs(R[7]) * s[1] - rz * s[2];
    default: return z - m->geom_rbound[g];
  }
}


}  // namespace

mjModel_* LoadMjcfString(const std::string& xml) {
  auto vfs = std::make_unique<mjVFS>();
  mj_defaultVFS(vfs.get());
  const char* kName = "wbc_model.xml";
  if (mj_makeEmptyFileVFS(vfs.get(), kName, static_cast<int>(xml.size())) != 0) {
    throw std::runtime_error("MuJoCo: cannot allocate a virtual file for the MJCF text");
  }
  std::memcpy(vfs->filedata[vfs->nfile - 1], xml.data(), xml.size());
  char error[1000] = "";
  mjModel* m = mj_loadXML(kName, vfs.get(), error, sizeof(error));
  mj_deleteVFS(vfs.get());
  if (m == nullptr) throw std::runtime_error(std::string("MuJoCo rejected the MJCF: ") + error);
  return m;
}

std::string WriteMjcf(const RobotDescription& description, const MjcfOptions& options,
                      std::vector<std::string>* warnings) {
  if (!(options.timestep_s > 0.0)) throw std::runtime_error("timestep must be > 0 s");
  if (!(options.floor_friction > 0.0)) throw std::runtime_error("floor friction must be > 0");
  if (!(options.contact_timeconst_s >= 2.0 * options.timestep_s)) {
    throw std::runtime_error("contact time constant must be at least 2 timesteps (MuJoCo's stability limit)");
  }
  auto state = description.group_states.find(options.home_state);
  if (options.scene && state == description.group_states.end()) {
    if (description.srdf_path.empty()) {
      throw std::runtime_error("a scene needs the SRDF group_state '" + options.home_state +
                               "' for its keyframe, and no SRDF was given (--srdf)");
    }
    throw std::runtime_error("SRDF '" + description.srdf_path + "' has no group_state '" + options.home_state +
                             "' for the scene keyframe: add it or choose another with --home");
  }
  Writer w(description, options, warnings);
  mjModel* m = LoadMjcfString(w.Write({}, 0));  // throws if MuJoCo rejects it
  mjData* d = mj_makeData(m);

  // The home pose: joints from the SRDF state, base at identity, z = 0 for now.
  std::vector<double> home(m->qpos0, m->qpos0 + m->nq);
  int free_adr = -1;
  if (description.floating_base) {
    free_adr = m->jnt_qposadr[mj_name2id(m, mjOBJ_JOINT, w.free_joint_name().c_str())];
    const Eigen::Vector3d p = w.root_position();
    const double pose[7] = {p.x(), p.y(), 0.0, 1.0, 0.0, 0.0, 0.0};
    std::copy(pose, pose + 7, home.begin() + free_adr);
  }
  if (state != description.group_states.end()) {
    for (const auto& j : description.joints) {
      auto v = state->second.find(j.name);
      const double q = v == state->second.end() ? 0.0 : v->second;
      home[m->jnt_qposadr[mj_name2id(m, mjOBJ_JOINT, j.name.c_str())]] =
          std::min(std::max(q, j.limits.lower), j.limits.upper);
    }
  }

  // Robot bodies that overlap at the zero pose or at home are excluded from
  // self-collision, like MoveIt's "Default" reason (the SRDF filter may have
  // been made for other collision shapes than the primitives used here).
  std::vector<std::vector<double>> reference_poses = {std::vector<double>(m->qpos0, m->qpos0 + m->nq)};
  if (state != description.group_states.end()) reference_poses.push_back(home);
  std::set<std::pair<std::string, std::string>> overlapping;
  for (const auto& q : reference_poses) {
    std::copy(q.begin(), q.end(), d->qpos);
    mj_fwdPosition(m, d);
    for (int c = 0; c < d->ncon; ++c) {
      const int b1 = m->geom_bodyid[d->contact[c].geom1];
      const int b2 = m->geom_bodyid[d->contact[c].geom2];
      if (b1 == 0 || b2 == 0) continue;
      std::string n1 = mj_id2name(m, mjOBJ_BODY, b1), n2 = mj_id2name(m, mjOBJ_BODY, b2);
      if (n2 < n1) std::swap(n1, n2);
      overlapping.insert({n1, n2});
    }
  }
  for (const auto& p : overlapping) {
    if (warnings != nullptr) {
      warnings->push_back("bodies '" + p.first + "' and '" + p.second +
                          "' overlap at the zero or home pose: their contact is excluded");
    }
  }
  w.AddDefaultExcludes({overlapping.begin(), overlapping.end()});

  std::vector<double> key;
  if (options.scene) {
    std::copy(home.begin(), home.end(), d->qpos);
    mj_kinematics(m, d);
    double lowest = INFINITY;
    for (int g = 0; g < m->ngeom; ++g) {
      if (m->geom_bodyid[g] != 0) lowest = std::min(lowest, LowestPoint(m, d, g));
    }
    if (free_adr >= 0 && std::isfinite(lowest)) home[free_adr + 2] = -lowest;
    key = home;
  }
  const int nu = m->nu;
  mj_deleteData(d);
  mj_deleteModel(m);

  const std::string xml = w.Write(key, nu);
  mj_deleteModel(LoadMjcfString(xml));
  return xml;
}

}  // namespace wbc::model
