tether_add_plugin(plane KINDS plane SOURCES plane.cpp)
