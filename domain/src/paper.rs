//! The paper's headline results (its LSTM on f, mean over its 5 users), the reference point that
//! the evaluation's report and the app's score guide quote.

/// R² and RMSE (rad) of the opening y_o, and R² and RMSE of the compliance y_c.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct PaperScores {
    /// `(R², RMSE in rad)` of y_o.
    pub opening: (f64, f64),
    /// `(R², RMSE)` of y_c.
    pub compliance: (f64, f64),
}

/// Per-user 3-fold cross-validation.
pub const CROSS_VALIDATION: PaperScores = PaperScores {
    opening: (0.74, 0.12),
    compliance: (0.72, 0.40),
};

/// The 180 s online run that switches modality every 30 s.
pub const ONLINE: PaperScores = PaperScores {
    opening: (0.81, 0.12),
    compliance: (0.55, 0.45),
};
