# OMPL 1.5.2 as an imported target: its CMake package defines only the variables OMPL_INCLUDE_DIRS and
# OMPL_LIBRARIES (ompl::ompl appears in 1.7), and its pkg-config file is broken on Debian 12. Shared by burstar's
# own build and by the installed burstarConfig.cmake, so that the exported burstar::burstar names the same
# target in both.
if(NOT TARGET burstar::ompl)
  if(BURSTAR_OMPL_TARGET_GLOBAL)
    add_library(burstar::ompl INTERFACE IMPORTED GLOBAL)
  else()
    add_library(burstar::ompl INTERFACE IMPORTED)
  endif()
  set_target_properties(burstar::ompl PROPERTIES
    INTERFACE_INCLUDE_DIRECTORIES "${OMPL_INCLUDE_DIRS}"
    INTERFACE_LINK_LIBRARIES "${OMPL_LIBRARIES}")
endif()
