// Checks a COLLADA file before Assimp reads it (docs/FORMAT.md, "What a hostile file can and
// cannot do"). Assimp 5.2's COLLADA reader trusts the file's counts and offsets: an index list
// shorter than its element says makes it read past its own arrays and allocate gigabytes from a
// few kilobytes (tools/fuzz.sh, tests/fuzz/regressions/fuzz_mesh). Here every count is checked
// against what the file holds, so the sizes Assimp works with are bounded by the file's size.
#include <tinyxml2.h>

#include <cstdint>
#include <cstdlib>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "internal/fcl_geometry.hpp"

namespace bolt
{
namespace detail
{
namespace
{
constexpr std::uint64_t kMaxOffsets = 64;  // <input offset="..."> in one primitive element

std::string lineOf(const tinyxml2::XMLElement *e)
{
    return "<" + std::string(e->Name()) + "> (line " + std::to_string(e->GetLineNum()) + ")";
}

/// A non-negative integer attribute: absent -> fallback; false when it is not one (or > limit).
bool uintAttr(const tinyxml2::XMLElement *e, const char *name, std::uint64_t fallback, std::uint64_t limit,
              std::uint64_t &out)
{
    const char *v = e->Attribute(name);
    if (!v)
    {
        out = fallback;
        return true;
    }
    char *end = nullptr;
    if (*v < '0' || *v > '9')
        return false;
    const unsigned long long x = std::strtoull(v, &end, 10);
    if (*end != '\0' || x > limit)
        return false;
    out = x;
    return true;
}

std::vector<std::string> tokens(const tinyxml2::XMLElement *e)
{
    std::vector<std::string> out;
    const char *t = e->GetText();
    if (!t)
        return out;
    std::istringstream in(t);
    for (std::string s; in >> s;)
        out.push_back(s);
    return out;
}

bool allUint(const std::vector<std::string> &ts, std::uint64_t limit, std::uint64_t &sum, std::uint64_t &max)
{
    sum = 0;
    max = 0;
    for (const std::string &s : ts)
    {
        if (s.empty() || s.size() > 10 || s.find_first_not_of("0123456789") != std::string::npos)
            return false;
        const std::uint64_t x = std::stoull(s);
        if (x > limit)
            return false;
        sum += x;
        max = std::max(max, x);
    }
    return true;
}

struct Check
{
    const std::string &path;
    std::uint64_t fileBytes;
    std::map<std::string, std::uint64_t> arrayCount;  // id -> count
    std::uint64_t maxAccessorCount = 0;
    Status status = Status::ok();

    bool fail(const tinyxml2::XMLElement *e, const std::string &what)
    {
        status = Status::error(path, lineOf(e), what);
        return false;
    }

    std::map<std::string, int> ids;  // every id="..." of the file

    // Pass 0: the ids.
    void collectIds(const tinyxml2::XMLElement *e)
    {
        for (; e; e = e->NextSiblingElement())
        {
            if (const char *id = e->Attribute("id"))
                ids.emplace(id, e->GetLineNum());
            collectIds(e->FirstChildElement());
        }
    }

    // Pass 1: arrays, every count attribute, and every local reference (source="#id",
    // url="#id", as inputs, accessors and instances use them) names an element of the file:
    // Assimp follows some of them without looking.
    bool arrays(const tinyxml2::XMLElement *e)
    {
        for (; e; e = e->NextSiblingElement())
        {
            for (const char *attr : {"source", "url"})
                if (const char *ref = e->Attribute(attr); ref && ref[0] == '#' && !ids.count(ref + 1))
                    return fail(e, std::string(attr) + "=\"" + ref + "\" names no element of the file");
            std::uint64_t count = 0;
            if (!uintAttr(e, "count", 0, fileBytes, count))
                return fail(e, "count must be a whole number no larger than the file");
            const std::string name = e->Name();
            if (name.size() > 6 && name.compare(name.size() - 6, 6, "_array") == 0)
            {
                const std::size_t n = tokens(e).size();
                if (!e->Attribute("count"))  // required by the schema; Assimp dereferences null without it
                    return fail(e, "has no count attribute");
                if (n != count)
                    return fail(
                        e, "count=\"" + std::to_string(count) + "\" but it holds " + std::to_string(n) + " values");
                if (const char *id = e->Attribute("id"))
                    arrayCount[id] = n;
            }
            if (!arrays(e->FirstChildElement()))
                return false;
        }
        return true;
    }

    // Pass 2: accessors and primitives.
    bool uses(const tinyxml2::XMLElement *e)
    {
        for (; e; e = e->NextSiblingElement())
        {
            const std::string name = e->Name();
            if (name == "accessor" && !accessor(e))
                return false;
            if ((name == "triangles" || name == "polylist" || name == "polygons" || name == "lines" ||
                 name == "linestrips" || name == "tristrips" || name == "trifans") &&
                !primitive(e, name))
                return false;
            if (!uses(e->FirstChildElement()))
                return false;
        }
        return true;
    }

    bool accessor(const tinyxml2::XMLElement *e)
    {
        std::uint64_t count = 0, stride = 1, offset = 0;
        if (!e->Attribute("count"))
            return fail(e, "has no count attribute");
        if (!uintAttr(e, "count", 0, fileBytes, count) || !uintAttr(e, "stride", 1, fileBytes, stride) ||
            !uintAttr(e, "offset", 0, fileBytes, offset) || stride == 0)
            return fail(e, "count, stride and offset must be whole numbers (stride at least 1)");
        const char *src = e->Attribute("source");
        if (!src || src[0] != '#' || !arrayCount.count(src + 1))
            return fail(e, "source must name an array of this file ('#id')");
        if (offset + count * stride > arrayCount[src + 1])
            return fail(e, "reads " + std::to_string(offset + count * stride) + " values of '" + (src + 1) +
                               "', which holds " + std::to_string(arrayCount[src + 1]));
        maxAccessorCount = std::max(maxAccessorCount, count);
        return true;
    }

    bool primitive(const tinyxml2::XMLElement *e, const std::string &name)
    {
        std::uint64_t count = 0, offsets = 0;
        if (!e->Attribute("count"))
            return fail(e, "has no count attribute");
        if (!uintAttr(e, "count", 0, fileBytes, count))
            return fail(e, "count must be a whole number");
        for (const auto *in = e->FirstChildElement("input"); in; in = in->NextSiblingElement("input"))
        {
            std::uint64_t off = 0, set = 0;
            if (!uintAttr(in, "offset", 0, kMaxOffsets - 1, off) || !uintAttr(in, "set", 0, 255, set))
                return fail(in, "offset must be 0.." + std::to_string(kMaxOffsets - 1) + " and set 0..255");
            offsets = std::max(offsets, off + 1);
        }
        if (offsets == 0)
            return fail(e, "has no <input>");
        std::uint64_t indices = 0, pElements = 0;
        for (const auto *p = e->FirstChildElement("p"); p; p = p->NextSiblingElement("p"))
        {
            const std::vector<std::string> ts = tokens(p);
            std::uint64_t sum = 0, max = 0;
            if (!allUint(ts, 0x7fffffff, sum, max))
                return fail(p, "indices must be whole numbers");
            if (max >= maxAccessorCount && !ts.empty())
                return fail(p, "index " + std::to_string(max) + " is past every source of the file (the largest has " +
                                   std::to_string(maxAccessorCount) + " elements)");
            if (ts.size() % offsets != 0)
                return fail(p, std::to_string(ts.size()) + " indices are not a multiple of the " +
                                   std::to_string(offsets) + " inputs");
            indices += ts.size();
            ++pElements;
        }
        std::uint64_t expected = 0;
        if (name == "triangles")
            expected = count * 3 * offsets;
        else if (name == "lines")
            expected = count * 2 * offsets;
        else if (name == "polylist")
        {
            const auto *vc = e->FirstChildElement("vcount");
            const std::vector<std::string> ts = vc ? tokens(vc) : std::vector<std::string>{};
            std::uint64_t sum = 0, max = 0;
            if (!vc || !allUint(ts, 0xffff, sum, max) || ts.size() != count)
                return fail(vc ? vc : e, "<vcount> must hold " + std::to_string(count) + " whole numbers");
            expected = sum * offsets;
        }
        else if (pElements > count)
            return fail(e, "count=\"" + std::to_string(count) + "\" but it has " + std::to_string(pElements) +
                               " <p> elements");  // polygons may also count <ph> (holes)
        else
            expected = indices;
        if (indices != expected)
            return fail(e, "holds " + std::to_string(indices) + " indices, its counts say " + std::to_string(expected));
        return true;
    }
};
}  // namespace

Status checkColladaFile(const std::string &path)
{
    std::ifstream in(path, std::ios::binary);
    if (!in)
        return Status::error(path, "mesh", "cannot open mesh file");
    std::stringstream ss;
    ss << in.rdbuf();
    const std::string xml = ss.str();
    tinyxml2::XMLDocument doc;
    if (doc.Parse(xml.data(), xml.size()) != tinyxml2::XML_SUCCESS)
        return Status::error(path, "line " + std::to_string(doc.ErrorLineNum()),
                             std::string("malformed COLLADA (XML): ") + doc.ErrorName());
    const tinyxml2::XMLElement *root = doc.FirstChildElement("COLLADA");
    if (!root)
        return Status::error(path, "COLLADA", "no <COLLADA> root element");
    Check c{path, xml.size(), {}, 0, Status::ok(), {}};
    c.collectIds(root);
    if (!c.arrays(root) || !c.uses(root))
        return c.status;
    return Status::ok();
}
}  // namespace detail
}  // namespace bolt
