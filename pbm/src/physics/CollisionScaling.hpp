#pragma once
// The one place where collision frequencies change between a simulated
// particle system and the population (cfd-dem.md section 7, Note).
//
// A DEM run measures C_P1(i,j) = N_col(i,j) / (N_i N_j dt): per pair of
// particles it falls as 1/N when the same bed is represented by more, smaller
// particles. What carries over is the collision rate of one particle of class
// i with the class-j particles per unit number fraction of class j:
//
//     omega(i,j) = C_P1(i,j) * N_total     [1/s, intensive]
//
// so that C_P1(i,j) N_j = omega(i,j) N_j / N_total in either system. The
// schedule holds omega; the population balance recovers its own C_P1 with
// the number of granules of its compartment.
#include <Eigen/Dense>

namespace pbm {

// From a per-pair frequency (DEM output) to the intensive frequency.
Eigen::MatrixXd intensiveCollisionFrequency(const Eigen::MatrixXd& pairFrequency, double particleCount);
// From the intensive frequency to per-pair frequencies of a population.
Eigen::MatrixXd pairCollisionFrequency(const Eigen::MatrixXd& intensiveFrequency, double particleCount);

} // namespace pbm
