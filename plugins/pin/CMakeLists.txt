tether_add_plugin(pin KINDS pin SOURCES pin.cpp)
