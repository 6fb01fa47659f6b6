#pragma once
// SRDF (MoveIt's semantic robot description): the parts Bolt uses. disable_collisions pairs
// (the allowed collision matrix), group_state named poses, groups (chains, joint lists,
// subgroups) for choosing planning joints. Parsed with tinyxml2; every link and joint name is
// checked against the RobotModel. Writing is used by `bolt acm`.
//
// Joint names with a namespace prefix ("baxter/left_s0") that are not in the model are
// matched without the prefix (up to the last '/'), as Baxter's published SRDF needs.
//
// Units: joint values in radians (revolute, continuous) or metres (prismatic). Srdf is a plain
// value; the functions are reentrant (no shared state).
#include <map>
#include <string>
#include <utility>
#include <vector>

#include "bolt/robot/model.hpp"
#include "bolt/util/status.hpp"

namespace bolt
{
struct DisabledPair
{
    std::string link1, link2;
    std::string reason;  ///< SRDF reason attribute ("Adjacent", "Never", "Default", "Always", ...)
};

struct GroupState
{
    std::string name, group;
    /// Joint name -> value (radians or metres), in file order.
    std::vector<std::pair<std::string, double>> values;
};

struct Group
{
    std::string name;
    std::vector<std::pair<std::string, std::string>> chains;  ///< (base_link, tip_link)
    std::vector<std::string> joints, links, subgroups;
};

struct Srdf
{
    std::string robotName;
    std::vector<Group> groups;
    std::vector<GroupState> groupStates;
    std::vector<DisabledPair> disabled;

    const GroupState *findState(const std::string &name) const;
    const Group *findGroup(const std::string &name) const;
};

/// Parses and validates against `model`. Errors name the file and the element.
Result<Srdf> loadSrdf(const std::string &path, const RobotModel &model);
/// Same, from a string (`file` names it in errors).
Result<Srdf> parseSrdf(const std::string &xml, const std::string &file, const RobotModel &model);

/// Planning joints of a group: its chains, joints and subgroups (recursively), movable
/// non-mimic joints only, in tree order per chain. Error when the group is unknown.
Result<std::vector<std::string>> groupJoints(const Srdf &srdf, const std::string &group, const RobotModel &model,
                                             const std::string &file);

/// A full planning configuration from a named state: variables the state does not mention
/// keep `base` (default: model.defaultConfiguration()). Unknown state: error.
Result<std::vector<double>> namedConfiguration(const Srdf &srdf, const std::string &state, const RobotModel &model,
                                               const std::vector<double> *base = nullptr);

/// Writes an SRDF with `srdf`'s groups, group states and disabled pairs (temp file + rename).
Status writeSrdf(const std::string &path, const Srdf &srdf);
std::string srdfToString(const Srdf &srdf);
}  // namespace bolt
