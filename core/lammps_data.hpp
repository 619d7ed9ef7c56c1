// Reader for LAMMPS data files of atom_style sphere (the format ../shared/peers/gen_scene.py
// writes): "N atoms", "xlo xhi" etc., an Atoms section "id type diameter density x y z" and
// an optional Velocities section "id vx vy vz wx wy wz". Units SI.
#pragma once

#include <array>
#include <string>
#include <vector>

#include "core/types.hpp"

namespace cascade {

struct LammpsAtom {
    long id = 0;
    double diameter = 0, density = 0;
    Vec3 position = Vec3::Zero(), velocity = Vec3::Zero(), angular_velocity = Vec3::Zero();
};

struct LammpsData {
    std::array<double, 2> x{0, 0}, y{0, 0}, z{0, 0};  // box bounds [m]
    std::vector<LammpsAtom> atoms;                    // sorted by id
};

// Throws std::runtime_error with the file, line and what is wrong.
LammpsData read_lammps_data(const std::string& path);

}  // namespace cascade
