# Recording -> PNG. OSMesa + stb only; never links the physics (swarmbox_sim).
