tether_add_plugin(orthogonal KINDS orthogonal SOURCES orthogonal.cpp)
