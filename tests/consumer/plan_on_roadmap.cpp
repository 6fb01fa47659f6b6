// A consumer of the installed Bolt library: loads a stored 2-D map roadmap and its map, plans
// one query with the Bolt planner and prints the path length.
//   plan_on_roadmap ROADMAP.h5 MAP.ppm X0 Y0 X1 Y1
#include <cstdio>
#include <cstdlib>
#include <memory>

#include "bolt/omplbridge/roadmap_planner.hpp"
#include "bolt/space/grid_map.hpp"
#include "bolt/space/map_space.hpp"
#include "bolt/storage/roadmap_file.hpp"

int main(int argc, char **argv)
{
    if (argc != 7)
    {
        std::fprintf(stderr, "usage: plan_on_roadmap ROADMAP.h5 MAP.ppm X0 Y0 X1 Y1\n");
        return 2;
    }
    auto file = bolt::readRoadmapFile(argv[1]);
    if (!file)
    {
        std::fprintf(stderr, "%s\n", file.status().toString().c_str());
        return 2;
    }
    auto map = bolt::loadGridMap(argv[2]);
    if (!map)
    {
        std::fprintf(stderr, "%s\n", map.status().toString().c_str());
        return 2;
    }
    const bolt::MapSpace space(std::make_shared<const bolt::GridMap>(std::move(*map)), 2, 1.0);
    bolt::silenceOmpl();
    bolt::RoadmapPlanner planner(space, file->roadmap, file->meta.delta);
    const std::vector<double> start{std::atof(argv[3]), std::atof(argv[4])},
        goal{std::atof(argv[5]), std::atof(argv[6])};
    const bolt::PlanResult r = planner.plan({start, goal}, 5.0);
    if (!r.solved)
    {
        std::fprintf(stderr, "not solved: %s\n", r.failure.c_str());
        return 1;
    }
    std::printf("solved: %zu states, length %.6f, %zu roadmap vertices\n", r.path.size(), r.stats.length,
                file->roadmap.numVertices());
    return 0;
}
