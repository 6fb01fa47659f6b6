// Convex hulls with Qhull (reentrant C library), triangulated output.
extern "C"
{
#include <libqhull_r/qhull_ra.h>
}

#include <cstdio>
#include <map>

#include "internal/fcl_geometry.hpp"

namespace bolt
{
namespace detail
{
MeshData convexHull(const std::vector<Eigen::Vector3d> &points)
{
    MeshData out;
    if (points.size() < 4)
        return out;
    std::vector<coordT> coords;
    coords.reserve(points.size() * 3);
    for (const auto &p : points)
    {
        coords.push_back(p.x());
        coords.push_back(p.y());
        coords.push_back(p.z());
    }
    qhT qhStorage;
    qhT *qh = &qhStorage;
    qh_zero(qh, stderr);
    char options[] = "qhull Qt";
    // outfile and errfile NULL: Qhull prints nothing.
    int rc = qh_new_qhull(qh, 3, static_cast<int>(points.size()), coords.data(), False, options, nullptr, nullptr);
    if (rc == 0)
    {
        std::map<int, int> remap;  // input point id -> hull vertex index
        facetT *facet;
        FORALLfacets
        {
            int ids[3], k = 0;
            vertexT *vertex, **vertexp;
            FOREACHvertex_(facet->vertices)
            {
                if (k < 3)
                {
                    int pid = qh_pointid(qh, vertex->point);
                    auto it = remap.find(pid);
                    if (it == remap.end())
                    {
                        it = remap.emplace(pid, static_cast<int>(out.vertices.size())).first;
                        out.vertices.push_back(points[static_cast<std::size_t>(pid)]);
                    }
                    ids[k] = it->second;
                }
                ++k;
            }
            if (k != 3)
                continue;
            const Eigen::Vector3d &a = out.vertices[static_cast<std::size_t>(ids[0])];
            const Eigen::Vector3d &b = out.vertices[static_cast<std::size_t>(ids[1])];
            const Eigen::Vector3d &c = out.vertices[static_cast<std::size_t>(ids[2])];
            Eigen::Vector3d n(facet->normal[0], facet->normal[1], facet->normal[2]);
            if ((b - a).cross(c - a).dot(n) < 0)
                std::swap(ids[1], ids[2]);
            out.triangles.push_back({ids[0], ids[1], ids[2]});
        }
    }
    qh_freeqhull(qh, !qh_ALL);
    int curlong = 0, totlong = 0;
    qh_memfreeshort(qh, &curlong, &totlong);
    return out;
}
}  // namespace detail
}  // namespace bolt
