# One static library per module; dependencies point one way:
#   util <- space <- lattice, graph <- spanner <- eval <- run
#   graph, lattice <- storage (HDF5 only here: roadmap files, checkpoints of the spanner's state as
#     data; and the tile spool file)
#   spanner, storage <- checkpoint (the checkpointed build) <- run
#   parallel (TBB only here: the Executor of util/executor.hpp)
#   cluster (MPI only here: the Peers of util/peers.hpp) <- run
#   render (cairo only here), omplbridge (OMPL only here)
#   export (GraphML, CSV) <- storage
set(BOLT_APP_MODULES run eval render)
function(bolt_module name)
  cmake_parse_arguments(M "" "" "SOURCES;PUBLIC_DEPS;PRIVATE_DEPS" ${ARGN})
  add_library(bolt_${name} STATIC ${M_SOURCES})
  add_library(bolt::${name} ALIAS bolt_${name})
  target_include_directories(bolt_${name} PUBLIC
    $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include> $<INSTALL_INTERFACE:include>)
  target_link_libraries(bolt_${name} PUBLIC ${M_PUBLIC_DEPS} PRIVATE ${M_PRIVATE_DEPS} bolt_warnings)
  set_target_properties(bolt_${name} PROPERTIES POSITION_INDEPENDENT_CODE ON EXPORT_NAME ${name})
  # The library modules are installed (README "Using Bolt as a library"); the application layer
  # (run: the CLI commands; eval: the verification and its test oracles; render: the pictures) is
  # not, and its headers live with the module, not under include/.
  if(NOT name IN_LIST BOLT_APP_MODULES)
    install(TARGETS bolt_${name} EXPORT boltTargets ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR})
  endif()
endfunction()

bolt_module(util SOURCES util/status.cpp util/rng.cpp util/hash.cpp util/atomic_file.cpp util/xml.cpp
  util/file_lock.cpp util/local_peers.cpp PRIVATE_DEPS Threads::Threads)
bolt_module(space SOURCES space/cspace.cpp space/grid_map.cpp space/map_space.cpp space/added_obstacles.cpp space/shortcut.cpp PUBLIC_DEPS bolt::util)
bolt_module(graph SOURCES graph/roadmap.cpp graph/adjacency.cpp graph/nearest.cpp graph/kd_index.cpp graph/frozen_roadmap.cpp PUBLIC_DEPS bolt::util
  Boost::headers PRIVATE_DEPS nanoflann::nanoflann)
bolt_module(lattice SOURCES lattice/lattice.cpp lattice/tile.cpp PUBLIC_DEPS bolt::space)
bolt_module(parallel SOURCES parallel/tbb_executor.cpp parallel/thread_executor.cpp PUBLIC_DEPS bolt::util PRIVATE_DEPS TBB::tbb)
bolt_module(spanner SOURCES spanner/params.cpp spanner/builder.cpp spanner/interface_store.cpp spanner/query.cpp spanner/sizing.cpp spanner/composite.cpp
  spanner/cluster.cpp spanner/delta.cpp PUBLIC_DEPS bolt::graph bolt::space bolt::lattice)
bolt_module(eval SOURCES eval/reference.cpp eval/prm_reference.cpp eval/verify.cpp eval/arm_verify.cpp eval/separation.cpp
  PUBLIC_DEPS bolt::spanner bolt::omplbridge
  PRIVATE_DEPS Threads::Threads)
target_include_directories(bolt_eval PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/eval/include>)
bolt_module(storage SOURCES storage/roadmap_file.cpp storage/checkpoint_file.cpp storage/checkpoint_log.cpp storage/tile_spool_file.cpp
  storage/file_guard.cpp PUBLIC_DEPS bolt::graph bolt::lattice PRIVATE_DEPS hdf5::hdf5 PkgConfig::XXHASH)
bolt_module(render SOURCES render/render.cpp PUBLIC_DEPS bolt::graph bolt::space PRIVATE_DEPS PkgConfig::CAIRO)
target_include_directories(bolt_render PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/render/include>)
bolt_module(omplbridge SOURCES omplbridge/ompl_space.cpp omplbridge/spars2_ompl.cpp omplbridge/gnat_index.cpp
  omplbridge/planner_data_file.cpp omplbridge/bolt_planner.cpp omplbridge/planner_core.cpp omplbridge/baselines.cpp PUBLIC_DEPS bolt::spanner
  PRIVATE_DEPS bolt::ompl bolt::storage)
# checkpoint: a build that checkpoints itself (resume or refuse, the tile spool, the checkpoint
# schedule and its forked writer, stop requests): the spanner's state written through storage.
bolt_module(checkpoint SOURCES checkpoint/checkpointed_build.cpp PUBLIC_DEPS bolt::spanner bolt::storage)
# cluster: the ranks of one build under mpirun or srun (MPI only here: the Peers of util/peers.hpp).
bolt_module(cluster SOURCES cluster/mpi_session.cpp PUBLIC_DEPS bolt::util PRIVATE_DEPS MPI::MPI_C)
# Benchmark baselines kept beside the module that owns their library (OMPL's GNAT, RRTConnect,
# PathSimplifier and SPARStwo) but not part of the installed API: their headers are visible to the
# build tree's tools, tests and application layer only.
target_include_directories(bolt_omplbridge PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/omplbridge/bench_include>)
# export: GraphML and CSV text exports of a stored roadmap (no third-party library; the OMPL
# export is in omplbridge).
bolt_module(export SOURCES export/graphml.cpp export/csv.cpp PUBLIC_DEPS bolt::storage)
bolt_module(run SOURCES run/job.cpp run/commands.cpp run/bench.cpp run/progress.cpp run/signals.cpp run/export_command.cpp
  run/query_command.cpp run/query_files.cpp run/verify_command.cpp run/build_setup.cpp run/estimate_command.cpp run/spars2_command.cpp run/arm_render_command.cpp run/command_support.cpp run/composite_command.cpp run/cluster_command.cpp
  PUBLIC_DEPS bolt::eval bolt::checkpoint bolt::storage bolt::export bolt::render bolt::omplbridge bolt::collision bolt::parallel bolt::cluster
  PRIVATE_DEPS yaml-cpp nlohmann_json::nlohmann_json TBB::tbb)
# The application layer's headers (the CLI commands, job files, progress, signals, bench) are
# not part of the installed API: they live with the module, not under include/.
target_include_directories(bolt_run PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/run/include>)

# ---- robot and collision modules (branch robot; self-contained block) ----
# robot: URDF/SRDF model and forward kinematics (urdfdom and tinyxml2 only here).
bolt_module(robot SOURCES robot/model.cpp robot/urdf_loader.cpp robot/srdf.cpp robot/kinematics.cpp
  PUBLIC_DEPS bolt::util Eigen3::Eigen PRIVATE_DEPS urdfdom::urdfdom_model tinyxml2::tinyxml2)
# collision: FCL world, per-thread contexts, ArmSpace, ACM generation (FCL, assimp, Qhull only here).
bolt_module(collision SOURCES collision/geometry.cpp collision/mesh_check.cpp collision/hull.cpp collision/checker.cpp collision/scene.cpp
  collision/arm_space.cpp collision/arm_loader.cpp collision/acm.cpp collision/robot_info.cpp
  PUBLIC_DEPS bolt::robot bolt::space PRIVATE_DEPS fcl assimp::assimp Qhull::qhull_r tinyxml2::tinyxml2)

# The umbrella target bolt::bolt: every library module.
add_library(bolt_all INTERFACE)
add_library(bolt::bolt ALIAS bolt_all)
set_target_properties(bolt_all PROPERTIES EXPORT_NAME bolt)
target_link_libraries(bolt_all INTERFACE bolt_util bolt_space bolt_graph bolt_lattice bolt_parallel bolt_spanner
  bolt_storage bolt_checkpoint bolt_cluster bolt_omplbridge bolt_export bolt_robot bolt_collision)
install(TARGETS bolt_all bolt_warnings EXPORT boltTargets)
install(DIRECTORY ${PROJECT_SOURCE_DIR}/include/bolt DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(EXPORT boltTargets NAMESPACE bolt:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/bolt)
include(CMakePackageConfigHelpers)
configure_package_config_file(${PROJECT_SOURCE_DIR}/cmake/bolt-config.cmake.in
  ${CMAKE_CURRENT_BINARY_DIR}/bolt-config.cmake INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/bolt)
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/bolt-config-version.cmake
  VERSION ${PROJECT_VERSION} COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/bolt-config.cmake ${CMAKE_CURRENT_BINARY_DIR}/bolt-config-version.cmake
  DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/bolt)
