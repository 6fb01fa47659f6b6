"""The figures the planner benchmarks keep from one `bolt verify --json` run of a robot job
(tools/bench_search_weight.sh, tools/bench_planner_settings.sh)."""


def figures(v):
    b, r = v["blocked"], v["random"]
    return {"blocked_p50_ms": b["bolt_p50_ms"], "blocked_p95_ms": b["bolt_p95_ms"],
            "blocked_search_mean_ms": b["bolt_mean_ms"]["search"],
            "blocked_simplify_mean_ms": b["bolt_mean_ms"]["simplify"],
            "rrt_blocked_p50_ms": b["rrt_p50_ms"], "random_p50_ms": r["bolt_p50_ms"],
            "blocked_solved": b["solved"], "blocked_queries": b["queries"], "blocked_with_reference": b["with_reference"],
            "random_solved": r["solved"], "random_queries": r["queries"],
            "blocked_mean_raw_ratio": b["mean_raw_ratio"], "blocked_worst_raw_ratio": b["worst_raw_ratio"],
            "blocked_mean_smoothed_ratio": b["mean_smoothed_ratio"], "random_mean_smoothed_ratio": r["mean_smoothed_ratio"],
            "blocked_within_bound": b["within_bound"], "blocked_solved_with_reference": b["solved_with_reference"],
            "random_within_bound": r["within_bound"], "random_solved_with_reference": r["solved_with_reference"],
            "recheck_failed": b["recheck_failed"] + r["recheck_failed"], "search_weight": v["search_weight"],
            "quick_weight": v.get("quick_weight", 1.0),
            "quick_rejected": b.get("quick_rejected", 0) + r.get("quick_rejected", 0)}
