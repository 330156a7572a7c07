# Workspace module tests (docs/workspace.md): maps, reachable workspace, dexterity (label: core).
foreach(module map workspace workspace_grid dexterity)
  stewart_add_test(NAME test_${module} SOURCES test_${module}.cpp LIBS Stewart::core LABELS core)
endforeach()
