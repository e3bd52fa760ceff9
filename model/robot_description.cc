#include "model/robot_description.h"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <functional>
#include <limits>
#include <set>
#include <sstream>
#include <stdexcept>

#include <Eigen/Geometry>
#include <tinyxml2.h>
#include <urdf_parser/urdf_parser.h>

#include "model/join.h"
#include "model/urdf_pose.h"

namespace wbc::model {
namespace {

// A frame sensor closer than this to its link origin is taken to sit at the
// origin of the link's parent joint (see the F/T rule in mjcf_writer.h).
constexpr double kCoincidentTolerance_m = 1e-9;

template <typename Map>
std::string JoinKeys(const Map& map) {
  std::vector<std::string> keys;
  for (const auto& kv : map) keys.push_back(kv.first);
  return Join(keys);
}

bool IsActuated(const urdf::Joint& joint) {
  return joint.type == urdf::Joint::REVOLUTE || joint.type == urdf::Joint::CONTINUOUS ||
         joint.type == urdf::Joint::PRISMATIC;
}

double LinkMass(const urdf::Link& link) { return link.inertial ? link.inertial->mass : 0.0; }

// Names of the <joint> elements directly under <robot>, in document order.
std::vector<std::string> JointDocumentOrder(const std::string& urdf_path) {
  tinyxml2::XMLDocument doc;
  if (doc.LoadFile(urdf_path.c_str()) != tinyxml2::XML_SUCCESS) {
    throw std::runtime_error("URDF '" + urdf_path + "': not readable XML: " + doc.ErrorStr());
  }
  const tinyxml2::XMLElement* robot = doc.FirstChildElement("robot");
  if (robot == nullptr) {
    throw std::runtime_error("URDF '" + urdf_path + "': no <robot> root element");
  }
  std::vector<std::string> order;
  for (const auto* e = robot->FirstChildElement("joint"); e != nullptr;
       e = e->NextSiblingElement("joint")) {
    const char* name = e->Attribute("name");
    if (name != nullptr) order.emplace_back(name);
  }
  return order;
}

void CheckReadable(const std::string& path, const char* what) {
  std::ifstream in(path);
  if (!in) {
    throw std::runtime_error(std::string("cannot open ") + what + " file '" + path +
                             "': check the path (it is relative to the working directory)");
  }
}

struct SrdfContext {
  const std::string& path;
  const urdf::ModelInterface& urdf;
  const std::vector<std::string>& actuated;  // URDF order
};

std::string SrdfError(const SrdfContext& c, const std::string& what) {
  return "SRDF '" + c.path + "': " + what;
}

void AppendUnique(std::vector<std::string>* out, const std::string& name) {
  if (std::find(out->begin(), out->end(), name) == out->end()) out->push_back(name);
}

void ParseSrdf(const SrdfContext& c, RobotDescription* d) {
  tinyxml2::XMLDocument doc;
  if (doc.LoadFile(c.path.c_str()) != tinyxml2::XML_SUCCESS) {
    throw std::runtime_error(SrdfError(c, std::string("not readable XML: ") + doc.ErrorStr()));
  }
  const tinyxml2::XMLElement* robot = doc.FirstChildElement("robot");
  if (robot == nullptr) throw std::runtime_error(SrdfError(c, "no <robot> root element"));

  auto attr = [&c](const tinyxml2::XMLElement* e, const char* name) {
    const char* v = e->Attribute(name);
    if (v == nullptr) {
      throw std::runtime_error(SrdfError(c, std::string("<") + e->Name() + "> on line " +
                                                std::to_string(e->GetLineNum()) +
                                                " has no '" + name + "' attribute"));
    }
    return std::string(v);
  };
  auto link_or_throw = [&](const std::string& name, const std::string& where) {
    urdf::LinkConstSharedPtr link = c.urdf.getLink(name);
    if (!link) {
      throw std::runtime_error(SrdfError(c, where + ": link '" + name + "' is not in the URDF"));
    }
    return link;
  };

  // Groups: collect the raw elements first, resolve subgroups recursively.
  std::map<std::string, const tinyxml2::XMLElement*> group_elems;
  std::vector<std::string> group_order;
  for (const auto* g = robot->FirstChildElement("group"); g != nullptr;
       g = g->NextSiblingElement("group")) {
    const std::string name = attr(g, "name");
    if (group_elems.count(name) != 0) {
      throw std::runtime_error(SrdfError(c, "group '" + name + "' is defined twice"));
    }
    group_elems[name] = g;
    group_order.push_back(name);
  }
  std::set<std::string> resolving;
  std::function<const std::vector<std::string>&(const std::string&)> resolve =
      [&](const std::string& name) -> const std::vector<std::string>& {
    auto done = d->groups.find(name);
    if (done != d->groups.end()) return done->second;
    auto it = group_elems.find(name);
    if (it == group_elems.end()) {
      throw std::runtime_error(SrdfError(c, "group '" + name + "' is used but not defined; groups are: " +
                                                JoinKeys(group_elems)));
    }
    if (!resolving.insert(name).second) {
      throw std::runtime_error(SrdfError(c, "group '" + name + "' contains itself"));
    }
    const std::string where = "group '" + name + "'";
    std::vector<std::string> joints;
    for (const auto* e = it->second->FirstChildElement(); e != nullptr; e = e->NextSiblingElement()) {
      const std::string tag = e->Name();
      if (tag == "joint") {
        const std::string jn = attr(e, "name");
        urdf::JointConstSharedPtr j = c.urdf.getJoint(jn);
        if (!j) throw std::runtime_error(SrdfError(c, where + ": joint '" + jn + "' is not in the URDF"));
        if (IsActuated(*j)) AppendUnique(&joints, jn);
      } else if (tag == "link") {
        urdf::LinkConstSharedPtr l = link_or_throw(attr(e, "name"), where);
        if (l->parent_joint && IsActuated(*l->parent_joint)) AppendUnique(&joints, l->parent_joint->name);
      } else if (tag == "chain") {
        const std::string base = attr(e, "base_link");
        const std::string tip = attr(e, "tip_link");
        link_or_throw(base, where);
        urdf::LinkConstSharedPtr l = link_or_throw(tip, where);
        std::vector<std::string> chain;  // tip -> base
        while (l && l->name != base) {
          if (l->parent_joint && IsActuated(*l->parent_joint)) chain.push_back(l->parent_joint->name);
          l = l->getParent();
        }
        if (!l) {
          throw std::runtime_error(SrdfError(c, where + ": chain base_link '" + base +
                                                    "' is not an ancestor of tip_link '" + tip + "'"));
        }
        for (auto r = chain.rbegin(); r != chain.rend(); ++r) AppendUnique(&joints, *r);
      } else if (tag == "group") {
        for (const auto& jn : resolve(attr(e, "name"))) AppendUnique(&joints, jn);
      }
    }
    resolving.erase(name);
    return d->groups[name] = joints;
  };
  for (const auto& name : group_order) resolve(name);

  // Force/torque frames: child links of the joints (or the links) of the group.
  auto ft = group_elems.find("force_torque_sensors");
  if (ft != group_elems.end()) {
    for (const auto* e = ft->second->FirstChildElement(); e != nullptr; e = e->NextSiblingElement()) {
      const std::string tag = e->Name();
      if (tag == "joint") {
        const std::string jn = attr(e, "name");
        urdf::JointConstSharedPtr j = c.urdf.getJoint(jn);
        if (!j) {
          throw std::runtime_error(SrdfError(c, "group 'force_torque_sensors': joint '" + jn +
                                                    "' is not in the URDF"));
        }
        AppendUnique(&d->force_torque_frames, j->child_link_name);
      } else if (tag == "link") {
        AppendUnique(&d->force_torque_frames, attr(e, "name"));
      }
    }
  }

  for (const auto* s = robot->FirstChildElement("group_state"); s != nullptr;
       s = s->NextSiblingElement("group_state")) {
    const std::string name = attr(s, "name");
    auto& values = d->group_states[name];
    for (const auto* j = s->FirstChildElement("joint"); j != nullptr; j = j->NextSiblingElement("joint")) {
      const std::string jn = attr(j, "name");
      if (std::find(c.actuated.begin(), c.actuated.end(), jn) == c.actuated.end()) {
        throw std::runtime_error(SrdfError(c, "group_state '" + name + "': joint '" + jn +
                                                  "' is not an actuated URDF joint; joints are: " +
                                                  Join(c.actuated)));
      }
      double v = 0.0;
      if (j->QueryDoubleAttribute("value", &v) != tinyxml2::XML_SUCCESS) {
        throw std::runtime_error(SrdfError(c, "group_state '" + name + "': joint '" + jn +
                                                  "' needs a numeric 'value' attribute"));
      }
      values[jn] = v;
    }
  }

  for (const auto* e = robot->FirstChildElement("disable_collisions"); e != nullptr;
       e = e->NextSiblingElement("disable_collisions")) {
    const std::string a = attr(e, "link1");
    const std::string b = attr(e, "link2");
    link_or_throw(a, "disable_collisions");
    link_or_throw(b, "disable_collisions");
    d->disabled_collisions.emplace_back(a, b);
  }

  for (const auto* e = robot->FirstChildElement("virtual_joint"); e != nullptr;
       e = e->NextSiblingElement("virtual_joint")) {
    const char* type = e->Attribute("type");
    if (type != nullptr && std::string(type) == "floating") d->floating_base = true;
  }
}

}  // namespace

int RobotDescription::JointIndex(const std::string& name) const {
  for (int i = 0; i < static_cast<int>(joints.size()); ++i) {
    if (joints[i].name == name) return i;
  }
  std::vector<std::string> names;
  for (const auto& j : joints) names.push_back(j.name);
  throw std::invalid_argument("joint '" + name + "' is not an actuated joint of '" + this->name +
                              "'; joints are: " + Join(names));
}

const std::vector<std::string>& RobotDescription::GroupJoints(const std::string& group) const {
  auto it = groups.find(group);
  if (it == groups.end()) {
    throw std::invalid_argument("group '" + group + "' is not in the SRDF of '" + name +
                                "'; groups are: " + (groups.empty() ? std::string("(none)") : JoinKeys(groups)));
  }
  return it->second;
}

RobotDescription LoadRobotDescription(const std::string& urdf_path, const std::string& srdf_path) {
  CheckReadable(urdf_path, "URDF");
  if (!srdf_path.empty()) CheckReadable(srdf_path, "SRDF");
  const std::vector<std::string> doc_order = JointDocumentOrder(urdf_path);

  urdf::ModelInterfaceSharedPtr urdf = urdf::parseURDFFile(urdf_path);
  if (!urdf) {
    throw std::runtime_error("URDF '" + urdf_path +
                             "': urdfdom could not parse it (its message is printed above): "
                             "check links, joints and that the tree has a single root");
  }

  RobotDescription d;
  d.name = urdf->getName();
  d.urdf_path = urdf_path;
  d.srdf_path = srdf_path;

  // Root: a "world" root with one joint to the base, or the URDF root itself.
  urdf::LinkConstSharedPtr root = urdf->getRoot();
  if (root->name == "world") {
    if (root->child_links.size() != 1) {
      throw std::runtime_error("URDF '" + urdf_path + "': link 'world' must have exactly one child (the base)");
    }
    const urdf::Joint& j = *root->child_joints[0];
    if (j.type == urdf::Joint::FLOATING) {
      d.floating_base = true;
    } else if (j.type != urdf::Joint::FIXED) {
      throw std::runtime_error("URDF '" + urdf_path + "': joint '" + j.name +
                               "' from 'world' must be floating or fixed");
    }
    d.root_link = j.child_link_name;
  } else {
    d.root_link = root->name;
  }

  for (const auto& name : doc_order) {
    urdf::JointConstSharedPtr j = urdf->getJoint(name);
    if (!j || !IsActuated(*j)) continue;
    if (j->type == urdf::Joint::PLANAR) continue;
    ActuatedJoint aj;
    aj.name = j->name;
    aj.parent_link = j->parent_link_name;
    aj.child_link = j->child_link_name;
    if (j->type == urdf::Joint::CONTINUOUS) {
      aj.limits.lower = -std::numeric_limits<double>::infinity();
      aj.limits.upper = std::numeric_limits<double>::infinity();
    }
    if (j->limits) {
      if (j->type != urdf::Joint::CONTINUOUS) {
        aj.limits.lower = j->limits->lower;
        aj.limits.upper = j->limits->upper;
      }
      aj.limits.velocity = j->limits->velocity;
      aj.limits.effort = j->limits->effort;
    } else if (j->type != urdf::Joint::CONTINUOUS) {
      throw std::runtime_error("URDF '" + urdf_path + "': joint '" + j->name + "' has no <limit>");
    }
    if (j->dynamics) aj.limits.damping = j->dynamics->damping;
    d.joints.push_back(aj);
  }
  std::vector<std::string> actuated;
  for (const auto& j : d.joints) actuated.push_back(j.name);

  if (!srdf_path.empty()) ParseSrdf(SrdfContext{srdf_path, *urdf, actuated}, &d);
  for (const auto& f : d.force_torque_frames) {
    if (!urdf->getLink(f)) {
      throw std::runtime_error("SRDF '" + srdf_path + "': force/torque frame '" + f + "' is not a URDF link");
    }
  }

  // Which links become MuJoCo bodies (the rule mjcf_writer.h documents): the
  // root, links on a moving joint, links with mass, and force/torque frames
  // that are not at the origin of the body they are fixed to.
  std::map<std::string, std::pair<std::string, Eigen::Isometry3d>> frame_of;  // link -> (body, X_BL)
  std::function<void(const urdf::LinkConstSharedPtr&)> visit = [&](const urdf::LinkConstSharedPtr& l) {
    bool body = l->name == d.root_link || LinkMass(*l) > 0.0 ||
                (l->parent_joint && l->parent_joint->type != urdf::Joint::FIXED);
    std::string body_link = l->name;
    Eigen::Isometry3d X_BL = Eigen::Isometry3d::Identity();
    if (!body) {
      const auto& parent = frame_of.at(l->parent_joint->parent_link_name);
      body_link = parent.first;
      X_BL = parent.second * ToIsometry(l->parent_joint->parent_to_joint_origin_transform);
      const bool ft = std::find(d.force_torque_frames.begin(), d.force_torque_frames.end(), l->name) !=
                      d.force_torque_frames.end();
      if (ft && X_BL.translation().norm() > kCoincidentTolerance_m) {
        body = true;
        body_link = l->name;
        X_BL = Eigen::Isometry3d::Identity();
      }
    }
    frame_of[l->name] = {body_link, X_BL};
    for (const auto& child : l->child_links) visit(child);
  };
  visit(urdf->getLink(d.root_link));

  // Frames in URDF document order of the links.
  tinyxml2::XMLDocument doc;
  doc.LoadFile(urdf_path.c_str());
  for (const auto* e = doc.FirstChildElement("robot")->FirstChildElement("link"); e != nullptr;
       e = e->NextSiblingElement("link")) {
    const char* name = e->Attribute("name");
    if (name == nullptr) continue;
    auto it = frame_of.find(name);
    if (it == frame_of.end()) continue;  // "world"
    NamedFrame f;
    f.name = name;
    f.body_link = it->second.first;
    const Eigen::Vector3d p = it->second.second.translation();
    const Eigen::Quaterniond q(it->second.second.linear());
    f.p_BF = {p.x(), p.y(), p.z()};
    f.quat_BF = {q.w(), q.x(), q.y(), q.z()};
    d.frames.push_back(f);
  }
  return d;
}

}  // namespace wbc::model
