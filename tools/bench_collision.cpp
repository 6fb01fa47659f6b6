// Collision-checking benchmark (issue 3). One run prints, per configuration: FK time; self-
// collision time of our checker and of a naive baseline (fcl::collide on every non-allowed pair in
// a fixed order, no bounding-volume test; once stopping at the first collision, once testing all
// pairs) for arm6 (primitives), ur5, dual_ur5 and yumi (meshes;
// yumi also as convex hulls); the mismatches between each exact variant and the baseline on the
// same random configurations; the hull mode's false positives; a motion check per edge; and the
// throughput of 1 and 2 threads. Machine-readable results go to --json FILE.
//
//   bolt_bench_collision [--configs N] [--yumi-configs N] [--edges N] [--shared DIR] [--json FILE]
#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include <chrono>
#include <ctime>
#include <cstdio>
#include <fstream>
#include <atomic>
#include <thread>

#include "bolt/collision/arm_space.hpp"
#include "bolt/collision/world.hpp"
#include "bolt/robot/kinematics.hpp"
#include "bolt/robot/srdf.hpp"
#include "bolt/util/rng.hpp"

using namespace bolt;
using Clock = std::chrono::steady_clock;

namespace
{
double microsSince(Clock::time_point t0, std::size_t n)
{
    return std::chrono::duration<double, std::micro>(Clock::now() - t0).count() / static_cast<double>(n);
}

struct Model
{
    std::string label;
    std::shared_ptr<const RobotModel> model;
    Srdf srdf;
};

bool load(const std::string &label, const std::string &urdf, const std::string &srdf, Model &out)
{
    auto m = loadRobotModel(urdf);
    if (!m)
    {
        std::fprintf(stderr, "%s\n", m.status().toString().c_str());
        return false;
    }
    out.label = label;
    out.model = std::make_shared<const RobotModel>(std::move(*m));
    auto s = loadSrdf(srdf, *out.model);
    if (!s)
    {
        std::fprintf(stderr, "%s\n", s.status().toString().c_str());
        return false;
    }
    out.srdf = std::move(*s);
    return true;
}

std::vector<double> randomConfigs(const RobotModel &m, std::size_t n, std::uint64_t seed)
{
    const auto lo = m.lowerBounds(), hi = m.upperBounds();
    std::vector<double> qs(n * lo.size());
    Rng rng(seed, 0);
    for (std::size_t s = 0; s < n; ++s)
        for (std::size_t i = 0; i < lo.size(); ++i)
            qs[s * lo.size() + i] = rng.uniform(lo[i], hi[i]);
    return qs;
}
}  // namespace

int main(int argc, char **argv)
{
    CLI::App app{"Bolt collision-checking benchmark"};
    std::size_t configs = 20000, yumiConfigs = 20000, edges = 2000;
    std::size_t threadRepeats = 20;
    std::string shared = BOLT_DEFAULT_SHARED_DIR, source = BOLT_DEFAULT_SOURCE_DIR, jsonPath;
    std::uint64_t seed = 1;
    app.add_option("--configs", configs, "random configurations per model (default 20000)");
    app.add_option("--thread-repeats", threadRepeats,
                   "passes over the configurations in the thread-scaling run (default 20)");
    app.add_option("--yumi-configs", yumiConfigs, "random configurations for yumi (default 20000)");
    app.add_option("--edges", edges, "random edges for the motion check (default 2000)");
    app.add_option("--shared", shared, "folder holding robots/ (third-party models)");
    app.add_option("--source", source, "Bolt source folder (our robots/)");
    app.add_option("--seed", seed, "seed (default 1)");
    app.add_option("--json", jsonPath, "write machine-readable results here");
    CLI11_PARSE(app, argc, argv);

    const std::string sr = shared + "/robots/";
    std::vector<Model> models(4);
    if (!load("arm6 (primitives)", source + "/robots/arm6/arm6.urdf", source + "/robots/arm6/arm6.srdf", models[0]) ||
        !load("ur5 (meshes)", sr + "ur5/ur5_robot.urdf", sr + "ur5/ur5_joint_limited_robot.srdf", models[1]) ||
        !load("dual_ur5 (meshes)", sr + "dual_ur5/dual_ur5.urdf", sr + "dual_ur5/dual_ur5.srdf", models[2]) ||
        !load("yumi (meshes)", sr + "yumi/yumi.urdf", sr + "yumi/yumi.srdf", models[3]))
        return 2;

    nlohmann::json results;
    results["configs"] = configs;
    results["yumi_configs"] = yumiConfigs;
    results["seed"] = seed;
    results["hardware_threads"] = std::thread::hardware_concurrency();
    std::printf("%-22s %8s %9s %11s %11s %7s %11s %7s %10s %9s\n", "model", "configs", "FK us", "exact us", "naive us",
                "speedup", "all-pairs", "speedup", "mismatch", "colliding");
    std::printf("%-22s %8s %9s %11s %11s %7s %11s %7s\n", "", "", "", "", "(stop at", "", "naive us", "");
    std::printf("%-22s %8s %9s %11s %11s %7s %11s %7s\n", "", "", "", "", "first hit)", "", "", "");
    struct Row
    {
        std::shared_ptr<const CollisionWorld> exact;
        std::vector<double> qs;
        std::vector<char> naiveAnswer;
    };
    std::vector<Row> rows(models.size());
    for (std::size_t k = 0; k < models.size(); ++k)
    {
        const Model &m = models[k];
        const std::size_t n = k == 3 ? yumiConfigs : configs, d = m.model->numVariables();
        Row &row = rows[k];
        row.qs = randomConfigs(*m.model, n, seed);
        auto w = CollisionWorld::create(m.model, m.srdf.disabled);
        if (!w)
        {
            std::fprintf(stderr, "%s\n", w.status().toString().c_str());
            return 2;
        }
        row.exact = *w;
        auto ctx = row.exact->makeContext();
        // FK alone.
        KinematicsData data(*m.model);
        auto t0 = Clock::now();
        for (std::size_t s = 0; s < n; ++s)
            forwardKinematics(*m.model, &row.qs[s * d], data);
        const double fk = microsSince(t0, n);
        std::vector<char> exact(n);
        row.naiveAnswer.resize(n);
        t0 = Clock::now();
        for (std::size_t s = 0; s < n; ++s)
            exact[s] = row.exact->inCollision(&row.qs[s * d], *ctx);
        const double tExact = microsSince(t0, n);
        t0 = Clock::now();
        for (std::size_t s = 0; s < n; ++s)
            row.naiveAnswer[s] = row.exact->inCollisionNaive(&row.qs[s * d], *ctx);
        const double tNaive = microsSince(t0, n);
        std::vector<char> all(n);
        t0 = Clock::now();
        for (std::size_t s = 0; s < n; ++s)
            all[s] = row.exact->inCollisionNaive(&row.qs[s * d], *ctx, false);
        const double tAll = microsSince(t0, n);
        std::size_t mismatches = 0, colliding = 0;
        for (std::size_t s = 0; s < n; ++s)
        {
            mismatches += exact[s] != row.naiveAnswer[s];
            mismatches += all[s] != row.naiveAnswer[s];
            colliding += row.naiveAnswer[s];
        }
        std::printf("%-22s %8zu %9.2f %11.2f %11.2f %6.2fx %11.2f %6.2fx %10zu %8.1f%%\n", m.label.c_str(), n, fk,
                    tExact, tNaive, tNaive / tExact, tAll, tAll / tExact, mismatches, 100.0 * colliding / n);
        results["self_collision"].push_back({{"model", m.label},
                                             {"configs", n},
                                             {"fk_us", fk},
                                             {"exact_us", tExact},
                                             {"naive_us", tNaive},
                                             {"speedup", tNaive / tExact},
                                             {"naive_all_pairs_us", tAll},
                                             {"speedup_all_pairs", tAll / tExact},
                                             {"mismatches", mismatches},
                                             {"colliding_fraction", static_cast<double>(colliding) / n},
                                             {"checked_pairs", row.exact->numCheckedPairs()},
                                             {"mesh_triangles", row.exact->numMeshTriangles()}});
    }

    // Convex hulls (yumi): speed and false positives against the exact meshes.
    {
        const Model &m = models[3];
        Row &row = rows[3];
        const std::size_t n = yumiConfigs, d = m.model->numVariables();
        WorldOptions wo;
        wo.convexHulls = true;
        auto w = CollisionWorld::create(m.model, m.srdf.disabled, {}, wo);
        if (!w)
        {
            std::fprintf(stderr, "%s\n", w.status().toString().c_str());
            return 2;
        }
        auto ctx = (*w)->makeContext();
        std::vector<char> hull(n);
        auto t0 = Clock::now();
        for (std::size_t s = 0; s < n; ++s)
            hull[s] = (*w)->inCollision(&row.qs[s * d], *ctx);
        const double tHull = microsSince(t0, n);
        std::size_t fp = 0, fn = 0, freeCount = 0;
        for (std::size_t s = 0; s < n; ++s)
        {
            freeCount += !row.naiveAnswer[s];
            fp += hull[s] && !row.naiveAnswer[s];
            fn += !hull[s] && row.naiveAnswer[s];
        }
        std::printf("%-22s %8zu %9s %11.2f %11s %7s %10s  false positives %zu (%.1f%% of free), false negatives %zu\n",
                    "yumi (convex hulls)", n, "", tHull, "", "", "", fp, freeCount ? 100.0 * fp / freeCount : 0.0, fn);
        results["yumi_hulls"] = {
            {"configs", n},          {"hull_us", tHull},          {"false_positives", fp},
            {"false_negatives", fn}, {"free_configs", freeCount}, {"hull_triangles", (*w)->numMeshTriangles()}};
    }

    // Motion check per edge: ArmSpace on ur5, edges from a random configuration to one within 0.5 rad
    // per joint, at the default resolution.
    {
        const Model &m = models[1];
        ArmSpace space(rows[1].exact);
        const std::size_t d = m.model->numVariables();
        Rng rng(seed, 1);
        std::vector<double> a(d * edges), b(d * edges);
        const auto lo = m.model->lowerBounds(), hi = m.model->upperBounds();
        for (std::size_t e = 0; e < edges; ++e)
            for (std::size_t i = 0; i < d; ++i)
            {
                a[e * d + i] = rng.uniform(lo[i], hi[i]);
                b[e * d + i] = std::clamp(a[e * d + i] + rng.uniform(-0.5, 0.5), lo[i], hi[i]);
            }
        std::size_t valid = 0, states = 0;
        auto t0 = Clock::now();
        for (std::size_t e = 0; e < edges; ++e)
            valid += space.checkMotion(&a[e * d], &b[e * d]);
        const double tEdge = microsSince(t0, edges);
        for (std::size_t e = 0; e < edges; ++e)
            states += space.motionSteps(&a[e * d], &b[e * d]);
        std::printf(
            "\nmotion check, ur5 meshes, resolution %.3f rad: %.1f us per edge (%zu edges, %.1f states per "
            "edge at most, %.1f%% valid)\n",
            space.options().resolution, tEdge, edges, static_cast<double>(states) / edges, 100.0 * valid / edges);
        results["motion"] = {{"model", m.label},
                             {"edges", edges},
                             {"us_per_edge", tEdge},
                             {"max_states_per_edge", static_cast<double>(states) / edges},
                             {"valid_fraction", static_cast<double>(valid) / edges},
                             {"resolution", space.options().resolution}};
    }

    // Threads: throughput of 1 and 2 threads on the same configurations (exact checker).
    std::printf("\n%-22s %14s %14s %8s %12s %12s\n", "threads", "1 thread /s", "2 threads /s", "ratio", "CPU us (1)",
                "CPU us (2)");
    for (std::size_t k : {std::size_t(1), std::size_t(2)})
    {
        const Model &m = models[k];
        const Row &row = rows[k];
        const std::size_t n = configs, d = m.model->numVariables();
        // Wall-clock throughput, and the CPU time each thread spent per check: on a loaded
        // machine the first shows the cores we got, the second whether threads slow each other.
        double cpuPerCheck = 0.0;
        std::size_t expectColliding = 0;  // the naive baseline's answers on these configurations
        for (std::size_t i = 0; i < n; ++i)
            expectColliding += row.naiveAnswer[i] != 0;
        auto run = [&](int threads)
        {
            // Steady-state throughput: every thread makes its context before the clock starts,
            // then all start together and share `threadRepeats` passes over the n configurations.
            const std::size_t total = n * threadRepeats;
            std::vector<std::thread> pool;
            std::vector<std::size_t> counts(static_cast<std::size_t>(threads), 0);
            std::vector<double> cpu(static_cast<std::size_t>(threads), 0.0);
            std::atomic<int> ready{0};
            std::atomic<bool> go{false};
            for (int t = 0; t < threads; ++t)
                pool.emplace_back(
                    [&, t]
                    {
                        auto ctx = row.exact->makeContext();
                        row.exact->inCollision(&row.qs[0], *ctx);  // touch the context once
                        ++ready;
                        while (!go.load(std::memory_order_acquire))
                            std::this_thread::yield();
                        timespec c0{}, c1{};
                        clock_gettime(CLOCK_THREAD_CPUTIME_ID, &c0);
                        std::size_t local = 0;  // no shared cache line in the loop
                        for (std::size_t s = static_cast<std::size_t>(t); s < total;
                             s += static_cast<std::size_t>(threads))
                            local += row.exact->inCollision(&row.qs[(s % n) * d], *ctx);
                        clock_gettime(CLOCK_THREAD_CPUTIME_ID, &c1);
                        counts[static_cast<std::size_t>(t)] = local;
                        cpu[static_cast<std::size_t>(t)] =
                            (c1.tv_sec - c0.tv_sec) * 1e6 + (c1.tv_nsec - c0.tv_nsec) * 1e-3;
                    });
            while (ready.load() < threads)
                std::this_thread::yield();
            const auto t0 = Clock::now();
            go.store(true, std::memory_order_release);
            for (auto &p : pool)
                p.join();
            const double wall = std::chrono::duration<double>(Clock::now() - t0).count();
            double cpuTotal = 0.0;
            std::size_t colliding = 0;
            for (int t = 0; t < threads; ++t)
            {
                cpuTotal += cpu[static_cast<std::size_t>(t)];
                colliding += counts[static_cast<std::size_t>(t)];
            }
            if (colliding != expectColliding * threadRepeats)
                std::printf("  MISMATCH: %zu colliding with %d threads, expected %zu\n", colliding, threads,
                            expectColliding * threadRepeats);
            cpuPerCheck = cpuTotal / static_cast<double>(total);
            return static_cast<double>(total) / wall;
        };
        const double one = run(1);
        const double cpuOne = cpuPerCheck;
        const double two = run(2);
        const double cpuTwo = cpuPerCheck;
        std::printf("%-22s %14.0f %14.0f %7.2fx %12.2f %12.2f\n", m.label.c_str(), one, two, two / one, cpuOne, cpuTwo);
        results["threads"].push_back({{"model", m.label},
                                      {"one_per_s", one},
                                      {"two_per_s", two},
                                      {"ratio", two / one},
                                      {"cpu_us_per_check_1", cpuOne},
                                      {"cpu_us_per_check_2", cpuTwo}});
    }
    if (!jsonPath.empty())
    {
        std::ofstream out(jsonPath);
        out << results.dump(2) << "\n";
    }
    return 0;
}
