# The physics library, one target per layer; dependencies point downward only
# (see ../shared/design/ARCHITECTURE.md and tests/layering_test.cmake). config (JSON -> plain
# structs) knows no physics layer and the physics layers know no config; assembly, above both,
# is where a Configuration meets physics.
add_subdirectory(common)
add_subdirectory(geometry)
add_subdirectory(flow)
add_subdirectory(dynamics)
add_subdirectory(clearance)
add_subdirectory(config)
add_subdirectory(loads)
add_subdirectory(trajectory)
add_subdirectory(assembly)
