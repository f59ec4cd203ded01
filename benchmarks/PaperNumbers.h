#pragma once

// The paper's results (Novosad, Penicka and Vonasek, RA-L 2023, Tables II
// and III), measured by its authors on an AMD Ryzen 7 6800HS; their
// comparison methods are their own re-implementations.

#include <map>
#include <string>
#include <vector>

namespace ctopprm::bench
{
    /// Table II: median computation time and the success rate (% of 100 runs) of each class.
    struct WindowsResult
    {
        double ms;
        std::vector<double> rates;
    };

    /// Table III: median time, the most paths of one run, mean and std of the
    /// path count, mean length of the n shortest paths (negative: N/A).
    struct CountResult
    {
        double ms;
        int best;
        double mean;
        double std;
        double nShortest;
    };

    inline const std::map<std::string, std::map<std::string, WindowsResult>> &paperTableII()
    {
        static const std::map<std::string, std::map<std::string, WindowsResult>> table{
            {"0-2-0",
             {{"CTopPRM", {41, {100, 100}}},
              {"RAPTOR", {75, {80, 64}}},
              {"BlockingSpheres", {36, {99, 94}}},
              {"P-D-PRM", {39, {54, 46}}}}},
            {"1-2-0",
             {{"CTopPRM", {54, {99, 100}}},
              {"RAPTOR", {65, {51, 42}}},
              {"BlockingSpheres", {55, {89, 94}}},
              {"P-D-PRM", {52, {35, 24}}}}},
            {"1-2-1",
             {{"CTopPRM", {51, {99, 99}}},
              {"RAPTOR", {35, {4, 7}}},
              {"BlockingSpheres", {51, {95, 58}}},
              {"P-D-PRM", {43, {9, 8}}}}},
            {"1s-2-1s",
             {{"CTopPRM", {48, {98, 97}}},
              {"RAPTOR", {42, {40, 26}}},
              {"BlockingSpheres", {86, {87, 91}}},
              {"P-D-PRM", {40, {42, 9}}}}},
            {"0-3-0",
             {{"CTopPRM", {70, {94, 100, 96}}},
              {"RAPTOR", {148, {94, 100, 92}}},
              {"BlockingSpheres", {53, {98, 98, 93}}},
              {"P-D-PRM", {49, {86, 98, 81}}}}},
            {"1-3-0",
             {{"CTopPRM", {51, {100, 71, 70}}},
              {"RAPTOR", {101, {100, 0, 0}}},
              {"BlockingSpheres", {41, {95, 2, 3}}},
              {"P-D-PRM", {38, {100, 0, 0}}}}},
            {"1-3-1",
             {{"CTopPRM", {47, {100, 89, 89}}},
              {"RAPTOR", {43, {41, 12, 10}}},
              {"BlockingSpheres", {51, {90, 78, 52}}},
              {"P-D-PRM", {41, {41, 9, 5}}}}},
            {"1s-3-1s",
             {{"CTopPRM", {54, {100, 99, 81}}},
              {"RAPTOR", {46, {86, 16, 14}}},
              {"BlockingSpheres", {85, {88, 89, 68}}},
              {"P-D-PRM", {21, {89, 9, 7}}}}},
        };
        return table;
    }

    /// Table III rows in the paper's order; the paper does not name the query
    /// of each row, so row k is compared with the scene's k-th query.
    inline const std::map<std::string, std::vector<std::map<std::string, CountResult>>> &paperTableIII()
    {
        static const std::map<std::string, std::vector<std::map<std::string, CountResult>>> table{
            {"poles",
             {{{"CTopPRM", {19, 19, 15.16, 3.76, 7.83}},
               {"RAPTOR", {14, 19, 13.71, 3.03, 7.75}},
               {"BlockingSpheres", {10, 11, 7.47, 1.48, 7.87}},
               {"P-D-PRM", {55, 19, 14.11, 1.82, 7.80}}},
              {{"CTopPRM", {16, 6, 4.80, 0.96, 7.79}},
               {"RAPTOR", {20, 5, 3.61, 0.94, -1}},
               {"BlockingSpheres", {14, 6, 3.42, 1.05, -1}},
               {"P-D-PRM", {135, 6, 4.42, 1.08, 7.79}}},
              {{"CTopPRM", {13, 11, 7.85, 1.71, 7.52}},
               {"RAPTOR", {7, 9, 7.28, 1.44, 7.54}},
               {"BlockingSpheres", {13, 8, 4.06, 1.08, 7.60}},
               {"P-D-PRM", {27, 8, 7.18, 0.84, 7.52}}}}},
            {"building",
             {{{"CTopPRM", {142, 25, 7.78, 4.43, 39.49}},
               {"RAPTOR", {29, 2, 0.41, 0.58, -1}},
               {"BlockingSpheres", {93, 7, 3.24, 1.18, 46.95}},
               {"P-D-PRM", {39, 1, 0.16, 0.37, -1}}},
              {{"CTopPRM", {151, 36, 8.74, 5.79, 35.93}},
               {"RAPTOR", {21, 1, 0.01, 0.10, -1}},
               {"BlockingSpheres", {114, 10, 2.85, 2.02, -1}},
               {"P-D-PRM", {35, 0, 0.00, 0.00, -1}}},
              {{"CTopPRM", {124, 11, 4.77, 1.74, 33.16}},
               {"RAPTOR", {29, 1, 0.06, 0.24, -1}},
               {"BlockingSpheres", {122, 7, 2.26, 1.17, -1}},
               {"P-D-PRM", {42, 1, 0.02, 0.14, -1}}}}},
        };
        return table;
    }
} // namespace ctopprm::bench
