# All third-party packages are Debian bookworm packages (see tools/deps.txt).
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(TBB REQUIRED)
find_package(Boost 1.74 REQUIRED COMPONENTS graph serialization filesystem system)
find_package(HDF5 REQUIRED COMPONENTS C)
find_package(yaml-cpp REQUIRED)
find_package(CLI11 REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(CAIRO REQUIRED IMPORTED_TARGET cairo)
find_package(nlohmann_json 3 REQUIRED)
# xxHash (Debian libxxhash-dev): the XXH3 hash of the file guard of HDF5 files (storage only).
pkg_check_modules(XXHASH REQUIRED IMPORTED_TARGET libxxhash)
# nanoflann (Debian libnanoflann-dev 1.4.3, whose CMake config calls itself 1.4.2): header only,
# target nanoflann::nanoflann; used only inside the graph module (src/graph/kd_index.cpp).
find_package(nanoflann 1.4 REQUIRED)

# OMPL 1.5.2 exports no target: wrap its variables in one, includes marked SYSTEM.
find_package(ompl 1.5 REQUIRED)
if(NOT TARGET bolt::ompl)
  add_library(bolt::ompl INTERFACE IMPORTED)
  set_target_properties(bolt::ompl PROPERTIES
    INTERFACE_INCLUDE_DIRECTORIES "${OMPL_INCLUDE_DIRS}"
    INTERFACE_SYSTEM_INCLUDE_DIRECTORIES "${OMPL_INCLUDE_DIRS}"
    INTERFACE_LINK_LIBRARIES "${OMPL_LIBRARIES};Boost::serialization;Boost::filesystem;Boost::system")
endif()

# Robot models and collision checking (modules robot and collision; see src/CMakeLists.txt).
# fcl gives target `fcl`; urdfdom gives urdfdom::urdfdom_model; assimp gives assimp::assimp;
# tinyxml2 (SRDF parsing and URDF pre-validation) gives tinyxml2::tinyxml2.
find_package(fcl 0.7 REQUIRED)
find_package(urdfdom REQUIRED)
find_package(assimp REQUIRED)
find_package(tinyxml2 REQUIRED)
# Qhull (Debian libqhull-dev): convex hulls of collision meshes; target Qhull::qhull_r.
find_package(Qhull REQUIRED)
# std::thread (eval: the PRM* reference checks its edges on several threads).
find_package(Threads REQUIRED)
# OpenMPI (Debian libopenmpi-dev): the cluster module only (bolt build over MPI ranks).
find_package(MPI REQUIRED COMPONENTS C)
