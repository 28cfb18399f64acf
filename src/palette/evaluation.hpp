// Agreement between predicted and human ratings: Pearson r, mean absolute and mean squared
// error, and the same errors for the baseline that predicts a constant (the training mean),
// as in thesis Table 4.1.
#pragma once
#include <vector>

namespace tessera::palette {

struct Evaluation {
    int n = 0;
    double r = 0, mae = 0, mse = 0, baseline_mae = 0, baseline_mse = 0;
};

// r is 0 when either side is constant.
Evaluation evaluate(const std::vector<double>& predicted, const std::vector<double>& actual, double baseline);

}  // namespace tessera::palette
