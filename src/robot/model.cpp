#include "bolt/robot/model.hpp"

#include <algorithm>
#include <cmath>

namespace bolt
{
const char *toString(JointType t)
{
    switch (t)
    {
        case JointType::Fixed:
            return "fixed";
        case JointType::Revolute:
            return "revolute";
        case JointType::Continuous:
            return "continuous";
        case JointType::Prismatic:
            return "prismatic";
    }
    return "?";
}

const char *toString(Geometry::Type t)
{
    switch (t)
    {
        case Geometry::Type::Box:
            return "box";
        case Geometry::Type::Sphere:
            return "sphere";
        case Geometry::Type::Cylinder:
            return "cylinder";
        case Geometry::Type::Mesh:
            return "mesh";
    }
    return "?";
}

std::vector<double> RobotModel::lowerBounds() const
{
    std::vector<double> out;
    for (int j : variableJoints_)
        out.push_back(joints_[static_cast<std::size_t>(j)].lower);
    return out;
}

std::vector<double> RobotModel::upperBounds() const
{
    std::vector<double> out;
    for (int j : variableJoints_)
        out.push_back(joints_[static_cast<std::size_t>(j)].upper);
    return out;
}

std::vector<std::uint8_t> RobotModel::wrappingVariables() const
{
    std::vector<std::uint8_t> out;
    for (int j : variableJoints_)
        out.push_back(joints_[static_cast<std::size_t>(j)].type == JointType::Continuous ? 1 : 0);
    return out;
}

std::vector<std::string> RobotModel::variableNames() const
{
    std::vector<std::string> out;
    for (int j : variableJoints_)
        out.push_back(joints_[static_cast<std::size_t>(j)].name);
    return out;
}

std::vector<double> RobotModel::defaultConfiguration() const
{
    std::vector<double> out;
    for (int j : variableJoints_)
    {
        const Joint &jt = joints_[static_cast<std::size_t>(j)];
        out.push_back(std::clamp(0.0, jt.lower, jt.upper));
    }
    return out;
}

int RobotModel::findLink(const std::string &name) const
{
    for (std::size_t i = 0; i < links_.size(); ++i)
        if (links_[i].name == name)
            return static_cast<int>(i);
    return -1;
}

int RobotModel::findJoint(const std::string &name) const
{
    for (std::size_t i = 0; i < joints_.size(); ++i)
        if (joints_[i].name == name)
            return static_cast<int>(i);
    return -1;
}

Result<RobotModel> RobotModel::build(std::string name, std::string file, std::vector<Link> links,
                                     std::vector<Joint> joints, const PlanningJoints &planning)
{
    const std::size_t nl = links.size(), nj = joints.size();
    if (nl == 0)
        return Status::error(file, "robot", "no links");
    // Each link has at most one parent joint.
    std::vector<int> parentJointOf(nl, -1);
    for (std::size_t j = 0; j < nj; ++j)
    {
        const Joint &jt = joints[j];
        if (jt.parentLink < 0 || jt.childLink < 0 || static_cast<std::size_t>(jt.parentLink) >= nl ||
            static_cast<std::size_t>(jt.childLink) >= nl)
            return Status::error(file, "joint '" + jt.name + "'", "parent or child link missing");
        if (parentJointOf[static_cast<std::size_t>(jt.childLink)] >= 0)
            return Status::error(
                file, "joint '" + jt.name + "'",
                "link '" + links[static_cast<std::size_t>(jt.childLink)].name + "' has two parent joints");
        parentJointOf[static_cast<std::size_t>(jt.childLink)] = static_cast<int>(j);
    }
    int root = -1;
    for (std::size_t l = 0; l < nl; ++l)
        if (parentJointOf[l] < 0)
        {
            if (root >= 0)
                return Status::error(
                    file, "link '" + links[l].name + "'",
                    "more than one root link (also '" + links[static_cast<std::size_t>(root)].name + "')");
            root = static_cast<int>(l);
        }
    if (root < 0)
        return Status::error(file, "robot", "no root link (the joints form a cycle)");
    // Depth-first preorder from the root, children in joint input order: a parent comes before
    // its children and each branch (e.g. one arm of a dual arm) is contiguous.
    std::vector<std::vector<int>> childJoints(nl);
    for (std::size_t j = 0; j < nj; ++j)
        childJoints[static_cast<std::size_t>(joints[j].parentLink)].push_back(static_cast<int>(j));
    std::vector<int> newLink(nl, -1), newJoint(nj, -1), order;
    std::vector<int> jointOrder;
    std::vector<int> stack{-1};  // joint indices; -1 stands for the root
    while (!stack.empty())
    {
        int j = stack.back();
        stack.pop_back();
        int l = j < 0 ? root : joints[static_cast<std::size_t>(j)].childLink;
        if (newLink[static_cast<std::size_t>(l)] >= 0)
            continue;
        newLink[static_cast<std::size_t>(l)] = static_cast<int>(order.size());
        order.push_back(l);
        if (j >= 0)
        {
            newJoint[static_cast<std::size_t>(j)] = static_cast<int>(jointOrder.size());
            jointOrder.push_back(j);
        }
        const auto &kids = childJoints[static_cast<std::size_t>(l)];
        for (auto it = kids.rbegin(); it != kids.rend(); ++it)
            stack.push_back(*it);
    }
    for (std::size_t l = 0; l < nl; ++l)
        if (newLink[l] < 0)
            return Status::error(file, "link '" + links[l].name + "'", "not connected to the root link (cycle)");

    RobotModel m;
    m.name_ = std::move(name);
    m.file_ = std::move(file);
    for (int j : jointOrder)
    {
        Joint jt = joints[static_cast<std::size_t>(j)];
        jt.parentLink = newLink[static_cast<std::size_t>(jt.parentLink)];
        jt.childLink = newLink[static_cast<std::size_t>(jt.childLink)];
        if (jt.mimicJoint >= 0)
            jt.mimicJoint = newJoint[static_cast<std::size_t>(jt.mimicJoint)];
        jt.variable = -1;
        if (jt.isMovable() && !(jt.lower <= jt.upper))
            return Status::error(m.file_, "joint '" + jt.name + "'", "lower limit above upper limit");
        m.joints_.push_back(std::move(jt));
    }
    for (int l : order)
    {
        Link lk = links[static_cast<std::size_t>(l)];
        int pj = parentJointOf[static_cast<std::size_t>(l)];
        lk.parentJoint = pj < 0 ? -1 : newJoint[static_cast<std::size_t>(pj)];
        lk.parentLink =
            pj < 0 ? -1 : newLink[static_cast<std::size_t>(joints[static_cast<std::size_t>(pj)].parentLink)];
        m.links_.push_back(std::move(lk));
    }
    for (std::size_t i = 0; i < m.links_.size(); ++i)
        for (std::size_t k = 0; k < i; ++k)
            if (m.links_[i].name == m.links_[k].name)
                return Status::error(m.file_, "link '" + m.links_[i].name + "'", "duplicate link name");
    for (std::size_t i = 0; i < m.joints_.size(); ++i)
        for (std::size_t k = 0; k < i; ++k)
            if (m.joints_[i].name == m.joints_[k].name)
                return Status::error(m.file_, "joint '" + m.joints_[i].name + "'", "duplicate joint name");

    // Mimic chains resolve to a non-mimic source; a cycle is an error.
    m.mimic_.assign(m.joints_.size(), MimicSource{});
    for (std::size_t j = 0; j < m.joints_.size(); ++j)
    {
        if (m.joints_[j].mimicJoint < 0)
            continue;
        MimicSource src{static_cast<int>(j), 1.0, 0.0};
        std::size_t steps = 0;
        while (m.joints_[static_cast<std::size_t>(src.joint)].mimicJoint >= 0)
        {
            const Joint &cur = m.joints_[static_cast<std::size_t>(src.joint)];
            // value(cur) = mult * value(next) + off; compose with what we have.
            src.offset = src.multiplier * cur.offset + src.offset;
            src.multiplier = src.multiplier * cur.multiplier;
            src.joint = cur.mimicJoint;
            if (++steps > m.joints_.size())
                return Status::error(m.file_, "joint '" + m.joints_[j].name + "'", "mimic cycle");
        }
        if (!m.joints_[static_cast<std::size_t>(src.joint)].isMovable())
            return Status::error(m.file_, "joint '" + m.joints_[j].name + "'", "mimics a fixed joint");
        m.mimic_[j] = src;
    }

    // Planning joints.
    std::vector<int> vars;
    auto eligible = [&](int j)
    { return m.joints_[static_cast<std::size_t>(j)].isMovable() && m.mimic_[static_cast<std::size_t>(j)].joint < 0; };
    if (!planning.chainBase.empty() || !planning.chainTip.empty())
    {
        const std::string field = "chain '" + planning.chainBase + "' -> '" + planning.chainTip + "'";
        int base = m.findLink(planning.chainBase), tip = m.findLink(planning.chainTip);
        if (base < 0)
            return Status::error(m.file_, field, "unknown link '" + planning.chainBase + "'");
        if (tip < 0)
            return Status::error(m.file_, field, "unknown link '" + planning.chainTip + "'");
        std::vector<int> chain;
        int l = tip;
        while (l != base && l >= 0)
        {
            int pj = m.links_[static_cast<std::size_t>(l)].parentJoint;
            if (pj >= 0 && eligible(pj))
                chain.push_back(pj);
            l = m.links_[static_cast<std::size_t>(l)].parentLink;
        }
        if (l != base)
            return Status::error(m.file_, field, "the links do not connect (base is not an ancestor of tip)");
        vars.assign(chain.rbegin(), chain.rend());
    }
    else if (!planning.joints.empty())
    {
        for (const std::string &n : planning.joints)
        {
            int j = m.findJoint(n);
            if (j < 0)
                return Status::error(m.file_, "joint '" + n + "'", "unknown planning joint");
            if (!eligible(j))
                return Status::error(m.file_, "joint '" + n + "'", "planning joint is fixed or a mimic");
            if (std::find(vars.begin(), vars.end(), j) != vars.end())
                return Status::error(m.file_, "joint '" + n + "'", "planning joint listed twice");
            vars.push_back(j);
        }
    }
    else
    {
        for (std::size_t j = 0; j < m.joints_.size(); ++j)
            if (eligible(static_cast<int>(j)))
                vars.push_back(static_cast<int>(j));
    }
    m.variableJoints_ = vars;
    for (std::size_t i = 0; i < vars.size(); ++i)
        m.joints_[static_cast<std::size_t>(vars[i])].variable = static_cast<int>(i);
    m.passive_.assign(m.joints_.size(), 0.0);
    for (std::size_t j = 0; j < m.joints_.size(); ++j)
        if (m.joints_[j].isMovable())
            m.passive_[j] = std::clamp(0.0, m.joints_[j].lower, m.joints_[j].upper);
    return m;
}
}  // namespace bolt
