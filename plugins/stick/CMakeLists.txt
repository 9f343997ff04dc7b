tether_add_plugin(stick KINDS stick SOURCES stick.cpp)
