tether_add_plugin(xpbd KINDS xpbd SOURCES xpbd.cpp)
