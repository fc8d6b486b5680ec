//! One entry point over the paper's five models: fit on training sequences, predict a sequence.

use handscope_locale::{Message, args};

use crate::dataset::{Sequence, common_width, labelled_rows};
use crate::linear::Linear;
use crate::lstm::{Lstm, LstmConfig, LstmReport};
use crate::mlp::{Mlp, MlpConfig, MlpReport};
use crate::svr::{Svr, SvrConfig, SvrReport};
use crate::{Dummy, TrainError};

/// The paper's model kinds.
#[derive(Clone, Copy, Debug, PartialEq, Eq, PartialOrd, Ord, Hash)]
pub enum ModelKind {
    /// The training mean.
    Dummy,
    /// Ordinary least squares.
    Linear,
    /// Two hidden layers of 100 ReLU units.
    Mlp,
    /// RBF support vector regression.
    Svr,
    /// Two stacked LSTM layers of 32 units.
    Lstm,
}

impl ModelKind {
    /// Every kind, in the paper's order.
    pub const ALL: [ModelKind; 5] = [
        ModelKind::Dummy,
        ModelKind::Linear,
        ModelKind::Mlp,
        ModelKind::Svr,
        ModelKind::Lstm,
    ];

    /// A short name: `dummy`, `linear`, `mlp`, `svr`, `lstm`.
    pub fn name(self) -> &'static str {
        match self {
            ModelKind::Dummy => "dummy",
            ModelKind::Linear => "linear",
            ModelKind::Mlp => "mlp",
            ModelKind::Svr => "svr",
            ModelKind::Lstm => "lstm",
        }
    }

    /// The kind called `name` (as [`ModelKind::name`] writes it).
    pub fn from_name(name: &str) -> Option<ModelKind> {
        ModelKind::ALL.into_iter().find(|kind| kind.name() == name)
    }
}

/// Which model to fit and the settings of each; the defaults are the paper's.
#[derive(Clone, Debug, PartialEq)]
pub struct FitConfig {
    /// The model to fit.
    pub kind: ModelKind,
    /// MLP settings.
    pub mlp: MlpConfig,
    /// SVR settings.
    pub svr: SvrConfig,
    /// LSTM settings.
    pub lstm: LstmConfig,
}

impl FitConfig {
    /// The paper's settings for `kind`.
    pub fn new(kind: ModelKind) -> FitConfig {
        FitConfig {
            kind,
            mlp: MlpConfig::default(),
            svr: SvrConfig::default(),
            lstm: LstmConfig::default(),
        }
    }
}

/// A trained model of any kind.
#[derive(Clone, Debug, PartialEq)]
pub enum Trained {
    /// The training mean.
    Dummy(Dummy),
    /// Ordinary least squares.
    Linear(Linear),
    /// The MLP.
    Mlp(Mlp),
    /// The two SVRs.
    Svr(Svr),
    /// The LSTM.
    Lstm(Lstm),
}

/// A trained model and the width of the feature rows it takes.
#[derive(Clone, Debug, PartialEq)]
pub struct Model {
    n_features: usize,
    trained: Trained,
}

/// What a fit used and how it went.
#[derive(Clone, Debug, PartialEq)]
pub struct FitReport {
    /// The model kind.
    pub kind: ModelKind,
    /// Frames in the training sequences.
    pub n_frames_total: usize,
    /// Frames the model was fitted on: the labelled ones, or the SVR's subsample.
    pub n_frames_used: usize,
    /// Per-kind details.
    pub detail: FitDetail,
}

/// Per-kind details of a fit.
#[derive(Clone, Debug, PartialEq)]
pub enum FitDetail {
    /// Closed-form fits: nothing more to say.
    None,
    /// The MLP's loss curve.
    Mlp(MlpReport),
    /// The SVR's subsampling and support vectors.
    Svr(SvrReport),
    /// The LSTM's losses.
    Lstm(LstmReport),
}

impl FitReport {
    /// One line for a report, e.g. `svr trained on 3000 of 18000 frames`.
    pub fn summary(&self) -> Message {
        Message::with(
            "train-fit-summary",
            &[
                ("kind", args::text(self.kind.name())),
                ("used", args::count(self.n_frames_used)),
                ("total", args::count(self.n_frames_total)),
            ],
        )
    }
}

impl Model {
    /// Fits `config.kind` to the training sequences, seeded (the same seed gives the same model).
    ///
    /// Errors when the sequences differ in width or are too short for the model; see each
    /// model's `fit`.
    pub fn fit(
        config: &FitConfig,
        train: &[Sequence],
        seed: u64,
    ) -> Result<(Model, FitReport), TrainError> {
        Model::fit_observed(config, train, seed, &mut |_| {})
    }

    /// [`Model::fit`], calling `on_epoch` after every epoch of an LSTM's fit (the other kinds
    /// have no epochs to report).
    pub fn fit_observed(
        config: &FitConfig,
        train: &[Sequence],
        seed: u64,
        on_epoch: &mut dyn FnMut(&LstmReport),
    ) -> Result<(Model, FitReport), TrainError> {
        let n_features = common_width(train)?;
        let n_frames_total = train.iter().map(Sequence::n_frames).sum();
        let mut report = FitReport {
            kind: config.kind,
            n_frames_total,
            n_frames_used: train.iter().map(Sequence::n_labelled).sum(),
            detail: FitDetail::None,
        };
        let trained = match config.kind {
            ModelKind::Lstm => {
                let (lstm, detail) = Lstm::fit_observed(&config.lstm, train, seed, on_epoch)?;
                report.detail = FitDetail::Lstm(detail);
                Trained::Lstm(lstm)
            }
            kind => {
                let rows = labelled_rows(train)?;
                match kind {
                    ModelKind::Dummy => {
                        let targets: Vec<[f64; 2]> =
                            rows.y.iter().map(|y| y.map(f64::from)).collect();
                        Trained::Dummy(Dummy::fit(&targets)?)
                    }
                    ModelKind::Linear => Trained::Linear(Linear::fit(&rows)?),
                    ModelKind::Mlp => {
                        let (mlp, detail) = Mlp::fit(&config.mlp, &rows, seed)?;
                        report.detail = FitDetail::Mlp(detail);
                        Trained::Mlp(mlp)
                    }
                    ModelKind::Svr | ModelKind::Lstm => {
                        let (svr, detail) = Svr::fit(&config.svr, &rows)?;
                        report.n_frames_used = detail.n_rows_used;
                        report.detail = FitDetail::Svr(detail);
                        Trained::Svr(svr)
                    }
                }
            }
        };
        Ok((
            Model {
                n_features,
                trained,
            },
            report,
        ))
    }

    /// The trained model.
    pub fn trained(&self) -> &Trained {
        &self.trained
    }

    /// Features per frame the model takes.
    pub fn n_features(&self) -> usize {
        self.n_features
    }

    /// The estimate `[y_o, y_c]` for every frame of `sequence` (its targets are ignored); a
    /// missing feature counts as 0, the training mean. The LSTM starts from zero state.
    ///
    /// Errors when the sequence's width is not the model's.
    pub fn predict(&self, sequence: &Sequence) -> Result<Vec<[f32; 2]>, TrainError> {
        if sequence.n_features() != self.n_features {
            return Err(TrainError::FeatureWidth {
                sequence_idx: 0,
                expected: self.n_features,
                found: sequence.n_features(),
            });
        }
        let x = sequence.imputed_features();
        let rows = x.chunks_exact(self.n_features);
        Ok(match &self.trained {
            Trained::Dummy(dummy) => {
                let mean = dummy.predict().map(|v| v as f32);
                vec![mean; sequence.n_frames()]
            }
            Trained::Linear(linear) => rows.map(|row| linear.predict_row(row)).collect(),
            Trained::Mlp(mlp) => mlp.predict(&x),
            Trained::Svr(svr) => rows.map(|row| svr.predict_row(row)).collect(),
            Trained::Lstm(lstm) => lstm.predict(&x),
        })
    }
}
