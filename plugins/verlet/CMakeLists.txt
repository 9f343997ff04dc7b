tether_add_plugin(verlet KINDS verlet SOURCES verlet.cpp)
