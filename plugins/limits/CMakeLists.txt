tether_add_plugin(limits
  KINDS min_distance max_distance distance_range angle_limit hinge_limit
  SOURCES limits.cpp distance_limits.cpp angle_limits.cpp)
