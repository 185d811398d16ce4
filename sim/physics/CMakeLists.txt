# Act + physics behind one interface (backend.hpp): the kinematic backend, and box2d/, the only
# folder that includes Box2D (linked privately: nothing above this layer sees it).
swarmbox_layer(physics FOLDER sim/physics
  SOURCES backend.cpp kinematic/kinematic_backend.cpp
          box2d/box2d_world.cpp box2d/box2d_backend.cpp box2d/diff_drive.cpp
  LAYERS scenario controllers geometry base PRIVATE box2d::box2d)
