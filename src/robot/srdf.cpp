#include "bolt/robot/srdf.hpp"

#include <tinyxml2.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>

#include <unistd.h>

#include "bolt/util/xml.hpp"

namespace bolt
{
namespace
{
std::string lineOf(const tinyxml2::XMLElement *e)
{
    return " (line " + std::to_string(e->GetLineNum()) + ")";
}

/// The model's name for an SRDF joint name: as is, or without a "namespace/" prefix.
std::string modelJointName(const std::string &n, const RobotModel &model)
{
    if (model.findJoint(n) >= 0)
        return n;
    auto slash = n.rfind('/');
    if (slash != std::string::npos && model.findJoint(n.substr(slash + 1)) >= 0)
        return n.substr(slash + 1);
    return {};
}
}  // namespace

const GroupState *Srdf::findState(const std::string &name) const
{
    for (const GroupState &s : groupStates)
        if (s.name == name)
            return &s;
    return nullptr;
}

const Group *Srdf::findGroup(const std::string &name) const
{
    for (const Group &g : groups)
        if (g.name == name)
            return &g;
    return nullptr;
}

Result<Srdf> loadSrdf(const std::string &path, const RobotModel &model)
{
    std::ifstream in(path, std::ios::binary);
    if (!in)
        return Status::error(path, "", "cannot open file");
    std::stringstream ss;
    ss << in.rdbuf();
    return parseSrdf(ss.str(), path, model);
}

Result<Srdf> parseSrdf(const std::string &xml, const std::string &file, const RobotModel &model)
{
    tinyxml2::XMLDocument doc;
    if (doc.Parse(xml.data(), xml.size()) != tinyxml2::XML_SUCCESS)
        return Status::error(file, "line " + std::to_string(doc.ErrorLineNum()),
                             std::string("malformed XML: ") + doc.ErrorName());
    const tinyxml2::XMLElement *robot = doc.FirstChildElement("robot");
    if (!robot)
        return Status::error(file, "robot", "no <robot> root element");
    Srdf out;
    if (const char *n = robot->Attribute("name"))
        out.robotName = n;
    auto needLink = [&](const tinyxml2::XMLElement *e, const char *attr, std::string &dst) -> Status
    {
        const char *v = e->Attribute(attr);
        const std::string field = "<" + std::string(e->Name()) + "> " + attr;
        if (!v)
            return Status::error(file, field, std::string("missing attribute") + lineOf(e));
        if (model.findLink(v) < 0)
            return Status::error(file, field + "='" + v + "'", "unknown link" + lineOf(e));
        dst = v;
        return Status::ok();
    };
    auto needJoint = [&](const tinyxml2::XMLElement *e, std::string &dst, const std::string &context) -> Status
    {
        const char *v = e->Attribute("name");
        if (!v)
            return Status::error(file, context + " <joint>", std::string("missing name") + lineOf(e));
        dst = modelJointName(v, model);
        if (dst.empty())
            return Status::error(file, context + " joint '" + v + "'", "unknown joint" + lineOf(e));
        return Status::ok();
    };

    for (const tinyxml2::XMLElement *e = robot->FirstChildElement(); e; e = e->NextSiblingElement())
    {
        const std::string tag = e->Name();
        if (tag == "disable_collisions")
        {
            DisabledPair p;
            if (Status st = needLink(e, "link1", p.link1); !st)
                return st;
            if (Status st = needLink(e, "link2", p.link2); !st)
                return st;
            if (const char *r = e->Attribute("reason"))
                p.reason = r;
            out.disabled.push_back(std::move(p));
        }
        else if (tag == "group")
        {
            Group g;
            const char *n = e->Attribute("name");
            if (!n)
                return Status::error(file, "<group>", "missing name" + lineOf(e));
            g.name = n;
            const std::string ctx = "group '" + g.name + "'";
            for (const tinyxml2::XMLElement *c = e->FirstChildElement(); c; c = c->NextSiblingElement())
            {
                const std::string ct = c->Name();
                if (ct == "chain")
                {
                    std::string b, t;
                    if (Status st = needLink(c, "base_link", b); !st)
                        return st;
                    if (Status st = needLink(c, "tip_link", t); !st)
                        return st;
                    g.chains.emplace_back(b, t);
                }
                else if (ct == "joint")
                {
                    std::string j;
                    if (Status st = needJoint(c, j, ctx); !st)
                        return st;
                    g.joints.push_back(j);
                }
                else if (ct == "link")
                {
                    std::string l;
                    if (Status st = needLink(c, "name", l); !st)
                        return st;
                    g.links.push_back(l);
                }
                else if (ct == "group")
                {
                    const char *sn = c->Attribute("name");
                    if (!sn)
                        return Status::error(file, ctx + " <group>", "missing name" + lineOf(c));
                    g.subgroups.emplace_back(sn);
                }
            }
            out.groups.push_back(std::move(g));
        }
        else if (tag == "group_state")
        {
            GroupState s;
            const char *n = e->Attribute("name");
            const char *gr = e->Attribute("group");
            if (!n || !gr)
                return Status::error(file, "<group_state>", "missing name or group" + lineOf(e));
            s.name = n;
            s.group = gr;
            const std::string ctx = "group_state '" + s.name + "'";
            for (const tinyxml2::XMLElement *c = e->FirstChildElement("joint"); c; c = c->NextSiblingElement("joint"))
            {
                std::string j;
                if (Status st = needJoint(c, j, ctx); !st)
                    return st;
                double v = 0.0;
                if (c->QueryDoubleAttribute("value", &v) != tinyxml2::XML_SUCCESS)
                    return Status::error(file, ctx + " joint '" + j + "'", "missing or bad value" + lineOf(c));
                s.values.emplace_back(j, v);
            }
            out.groupStates.push_back(std::move(s));
        }
        else if (tag == "passive_joint")
        {
            std::string j;
            if (Status st = needJoint(e, j, "passive_joint"); !st)
                return st;
        }
        // virtual_joint, end_effector and others are not used by Bolt.
    }
    for (const Group &g : out.groups)
        for (const std::string &sg : g.subgroups)
            if (!out.findGroup(sg))
                return Status::error(file, "group '" + g.name + "'", "unknown subgroup '" + sg + "'");
    for (const GroupState &s : out.groupStates)
        if (!out.findGroup(s.group) && !out.groups.empty())
            return Status::error(file, "group_state '" + s.name + "'", "unknown group '" + s.group + "'");
    return out;
}

Result<std::vector<std::string>> groupJoints(const Srdf &srdf, const std::string &group, const RobotModel &model,
                                             const std::string &file)
{
    std::vector<std::string> out;
    std::set<std::string> visiting;
    // Depth-first over subgroups; a group cycle is an error.
    struct Walker
    {
        const Srdf &srdf;
        const RobotModel &model;
        const std::string &file;
        std::vector<std::string> &out;
        std::set<std::string> &visiting;
        Status walk(const std::string &name)
        {
            const Group *g = srdf.findGroup(name);
            if (!g)
                return Status::error(file, "group '" + name + "'", "unknown group");
            if (!visiting.insert(name).second)
                return Status::error(file, "group '" + name + "'", "group contains itself");
            auto add = [&](int j)
            {
                const Joint &jt = model.joints()[static_cast<std::size_t>(j)];
                if (jt.isMovable() && model.mimicSources()[static_cast<std::size_t>(j)].joint < 0 &&
                    std::find(out.begin(), out.end(), jt.name) == out.end())
                    out.push_back(jt.name);
            };
            for (const auto &c : g->chains)
            {
                int base = model.findLink(c.first), l = model.findLink(c.second);
                std::vector<int> chain;
                while (l >= 0 && l != base)
                {
                    const Link &lk = model.links()[static_cast<std::size_t>(l)];
                    if (lk.parentJoint >= 0)
                        chain.push_back(lk.parentJoint);
                    l = lk.parentLink;
                }
                if (l != base)
                    return Status::error(file, "group '" + name + "' chain '" + c.first + "' -> '" + c.second + "'",
                                         "the links do not connect");
                for (auto it = chain.rbegin(); it != chain.rend(); ++it)
                    add(*it);
            }
            for (const std::string &j : g->joints)
                add(model.findJoint(j));
            for (const std::string &sg : g->subgroups)
                if (Status st = walk(sg); !st)
                    return st;
            visiting.erase(name);
            return Status::ok();
        }
    } w{srdf, model, file, out, visiting};
    if (Status st = w.walk(group); !st)
        return st;
    return out;
}

Result<std::vector<double>> namedConfiguration(const Srdf &srdf, const std::string &state, const RobotModel &model,
                                               const std::vector<double> *base)
{
    const GroupState *s = srdf.findState(state);
    if (!s)
        return Status::error("", "group_state '" + state + "'", "unknown named state");
    std::vector<double> q = base ? *base : model.defaultConfiguration();
    for (const auto &jv : s->values)
    {
        int j = model.findJoint(jv.first);
        int var = j >= 0 ? model.joints()[static_cast<std::size_t>(j)].variable : -1;
        if (var >= 0)
            q[static_cast<std::size_t>(var)] = jv.second;
    }
    return q;
}

std::string srdfToString(const Srdf &srdf)
{
    std::ostringstream o;
    o << "<?xml version=\"1.0\"?>\n<robot name=\"" << xmlEscape(srdf.robotName) << "\">\n";
    o.precision(17);
    for (const Group &g : srdf.groups)
    {
        o << "  <group name=\"" << xmlEscape(g.name) << "\">\n";
        for (const auto &c : g.chains)
            o << "    <chain base_link=\"" << xmlEscape(c.first) << "\" tip_link=\"" << xmlEscape(c.second) << "\"/>\n";
        for (const auto &j : g.joints)
            o << "    <joint name=\"" << xmlEscape(j) << "\"/>\n";
        for (const auto &l : g.links)
            o << "    <link name=\"" << xmlEscape(l) << "\"/>\n";
        for (const auto &s : g.subgroups)
            o << "    <group name=\"" << xmlEscape(s) << "\"/>\n";
        o << "  </group>\n";
    }
    for (const GroupState &s : srdf.groupStates)
    {
        o << "  <group_state name=\"" << xmlEscape(s.name) << "\" group=\"" << xmlEscape(s.group) << "\">\n";
        for (const auto &jv : s.values)
            o << "    <joint name=\"" << xmlEscape(jv.first) << "\" value=\"" << jv.second << "\"/>\n";
        o << "  </group_state>\n";
    }
    for (const DisabledPair &p : srdf.disabled)
        o << "  <disable_collisions link1=\"" << xmlEscape(p.link1) << "\" link2=\"" << xmlEscape(p.link2)
          << "\" reason=\"" << xmlEscape(p.reason) << "\"/>\n";
    o << "</robot>\n";
    return o.str();
}

Status writeSrdf(const std::string &path, const Srdf &srdf)
{
    // Crash-safe: temp file, flush, fsync, rename.
    const std::string tmp = path + ".tmp";
    const std::string text = srdfToString(srdf);
    std::FILE *f = std::fopen(tmp.c_str(), "wb");
    if (!f)
        return Status::error(path, "", "cannot write file");
    const bool written =
        std::fwrite(text.data(), 1, text.size(), f) == text.size() && std::fflush(f) == 0 && ::fsync(::fileno(f)) == 0;
    if (std::fclose(f) != 0 || !written)
    {
        std::remove(tmp.c_str());
        return Status::error(path, "", "write failed");
    }
    std::error_code ec;
    std::filesystem::rename(tmp, path, ec);
    if (ec)
        return Status::error(path, "", "rename failed: " + ec.message());
    return Status::ok();
}
}  // namespace bolt
