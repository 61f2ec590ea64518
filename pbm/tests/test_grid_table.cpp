// The dissertation's 8 x 8 x 8 grid (eqs 6.42-6.44) against Table 6.4.
//
// The printed table is not digit-exact against its own coefficients (bin 2
// gas: 1.92e-15 * 4.5 = 8.64e-15, printed 8.62e-15; bin 4 solid: 4.683e-12,
// printed 4.67e-12), so the check is to the table's precision plus that
// printing noise: volumes to 0.3 %, percentages to 0.07 points, diameters to
// 0.1 %. The diameter of bin 1 (72.7 um) is the pre-blend's measured D_p.
#include <fstream>
#include <sstream>

#include "grid/Grid.hpp"
#include "support/Check.hpp"

int main(int argc, char** argv)
{
    pbmtest::Checks check;
    if (argc < 2) { std::printf("usage: test_grid_table table.csv\n"); return 2; }
    std::ifstream in(argv[1]);
    check.isTrue(std::string("table found at ") + argv[1], bool(in));
    if (!in) return check.exitCode();

    const pbm::Grid grid(pbm::Axis::geometric(1.92e-13, 2.9, 8), pbm::Axis::geometric(7.66e-15, 5.0, 8),
                         pbm::Axis::geometric(1.92e-15, 4.5, 8));
    check.isTrue("grid has 512 bins", grid.binCount() == 512);
    std::string line;
    std::getline(in, line); // header
    int rows = 0;
    while (std::getline(in, line)) {
        std::stringstream ss(line);
        std::string cell;
        std::vector<double> v;
        while (std::getline(ss, cell, ',')) v.push_back(std::stod(cell));
        const int i = static_cast<int>(v[0]) - 1;
        const int bin = grid.index(i, i, i);
        const double s = grid.solid(bin), l = grid.liquid(bin), g = grid.gas(bin), V = grid.volume(bin);
        const std::string tag = "bin " + std::to_string(i + 1) + " ";
        check.relative(tag + "solid volume", s, v[1], 3e-3);
        check.absolute(tag + "solid %", 100 * s / V, v[2], 0.06);
        check.relative(tag + "liquid volume", l, v[3], 3e-3);
        check.absolute(tag + "liquid %", 100 * l / V, v[4], 0.07);
        check.relative(tag + "gas volume", g, v[5], 3e-3);
        check.absolute(tag + "gas %", 100 * g / V, v[6], 0.06);
        check.relative(tag + "total volume", V, v[7], 3e-3);
        check.relative(tag + "diameter (um)", 1e6 * grid.diameter(bin), v[8], 1e-3);
        ++rows;
    }
    check.isTrue("table has 8 rows", rows == 8);
    return check.exitCode();
}
