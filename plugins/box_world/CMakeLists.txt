tether_add_plugin(box_world KINDS box_world SOURCES box_world.cpp)
