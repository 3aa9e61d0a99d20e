//! The error types of this crate: grid (co-parameter) errors, graph errors,
//! configuration errors and weight-table / persistence errors.

use thiserror::Error;

use crate::{CellIndex, EdgeId, FamilyId};

/// A co-parameter or cell given to a [`CellGrid`](crate::CellGrid) that does not fit it.
#[derive(Debug, Clone, PartialEq, Error)]
pub enum GridError {
    /// `theta` has the wrong number of coordinates.
    #[error("co-parameter has {got} coordinates, the family has dimension {expected}")]
    ThetaLength {
        /// The family's co-parameter dimension.
        expected: usize,
        /// The length of the given theta.
        got: usize,
    },
    /// A coordinate is outside [0, 1] or not a number (no clamping is done).
    #[error("co-parameter coordinate {axis} is {value}, outside [0, 1]")]
    ThetaOutOfRange {
        /// The offending axis.
        axis: usize,
        /// The offending value (may be NaN or infinite).
        value: f64,
    },
    /// A cell index is not below the grid's cell count.
    #[error("{cell} is out of range: the family has {count} cells")]
    CellOutOfRange {
        /// The offending cell.
        cell: CellIndex,
        /// The number of cells of the grid.
        count: u32,
    },
    /// A grid with a co-parameter dimension above zero was asked for zero cells per dimension.
    #[error("a grid needs at least one cell per dimension")]
    ZeroCells,
    /// `cells_per_dim ^ dim` exceeds [`MAX_CELLS_PER_FAMILY`](crate::MAX_CELLS_PER_FAMILY).
    #[error("{cells_per_dim}^{dim} cells exceed the limit of {limit} cells per family")]
    TooManyCells {
        /// The co-parameter dimension.
        dim: usize,
        /// Cells per dimension.
        cells_per_dim: u32,
        /// The limit.
        limit: u32,
    },
}

/// An error of the family graph: an unknown id, a forbidden edge, or a bad co-parameter.
#[derive(Debug, Clone, PartialEq, Error)]
pub enum GraphError {
    /// No family has this id in this graph.
    #[error("unknown {0}")]
    UnknownFamily(FamilyId),
    /// No edge has this id in this graph.
    #[error("unknown {0}")]
    UnknownEdge(EdgeId),
    /// Family names are unique within a graph.
    #[error("a family named {0:?} already exists")]
    DuplicateName(String),
    /// A family never transitions to itself.
    #[error("no edge from a family to itself ({0})")]
    SelfLoop(FamilyId),
    /// The edge already exists.
    #[error("the edge {from} -> {to} already exists")]
    DuplicateEdge {
        /// Source family.
        from: FamilyId,
        /// Destination family.
        to: FamilyId,
    },
    /// The graph has no edge between these families.
    #[error("the graph has no edge {from} -> {to}")]
    NoSuchEdge {
        /// Source family.
        from: FamilyId,
        /// Destination family.
        to: FamilyId,
    },
    /// A co-parameter or cell does not fit the family's grid.
    #[error("{family}: {error}")]
    Grid {
        /// The family whose grid was asked.
        family: FamilyId,
        /// What was wrong.
        #[source]
        error: GridError,
    },
    /// The graph has `u32::MAX` families or edges already.
    #[error("the graph is full: ids are 32-bit")]
    Full,
}

/// A [`WeightConfig`](crate::WeightConfig) value that is not allowed.
#[derive(Debug, Clone, PartialEq, Error)]
pub enum ConfigError {
    /// A value is NaN or infinite.
    #[error("{field} is {value}: it must be finite")]
    NonFinite {
        /// The field name.
        field: &'static str,
        /// The value.
        value: f64,
    },
    /// A value is negative.
    #[error("{field} is {value}: it must not be negative")]
    Negative {
        /// The field name.
        field: &'static str,
        /// The value.
        value: f64,
    },
    /// The base weight must be strictly positive (weights stay strictly positive).
    #[error("base_weight is {0}: it must be strictly positive")]
    BaseWeightNotPositive(f64),
    /// The cutoff is a fraction of the penalty: it must be at most 1.
    #[error("cutoff is {0}: it is a fraction of the penalty and must be at most 1")]
    CutoffAboveOne(f64),
    /// At least one cell per dimension.
    #[error("cells_per_dim must be at least 1")]
    ZeroCells,
}

/// An error of the weight tables: a bad id or co-parameter, a bad config, or a
/// saved file that does not fit the graph.
#[derive(Debug, Error)]
pub enum WeightError {
    /// A bad family, edge, co-parameter or cell.
    #[error(transparent)]
    Graph(#[from] GraphError),
    /// The configuration is invalid.
    #[error("invalid weight config: {0}")]
    Config(#[from] ConfigError),
    /// The tables would hold more entries than the memory budget allows
    /// ([`MAX_TABLE_ENTRIES`](crate::MAX_TABLE_ENTRIES)); counted at least up to the limit.
    #[error(
        "the weight tables would hold {entries} entries or more, the limit is {limit} \
         (the planner's 1 GiB memory budget): use fewer cells or fewer edges"
    )]
    TooLarge {
        /// Entries requested (at least; counting stops past the limit).
        entries: u64,
        /// The limit.
        limit: u64,
    },
    /// The families would have more cells in all than the memory budget allows
    /// ([`MAX_TOTAL_CELLS`](crate::MAX_TOTAL_CELLS)).
    #[error(
        "the families would have {cells} cells in all, the limit is {limit} \
         (the planner's 1 GiB memory budget): use fewer cells"
    )]
    TooManyCells {
        /// Cells requested.
        cells: u64,
        /// The limit.
        limit: u64,
    },
    /// The weights were built for a graph of another shape.
    #[error("these weights were built for another graph (shape {expected:#x}, given {got:#x})")]
    GraphMismatch {
        /// Shape id the weights were built for.
        expected: u64,
        /// Shape id of the graph given.
        got: u64,
    },
    /// Saved weights do not fit the graph they are loaded into.
    #[error("saved weights do not fit the graph: {0}")]
    Load(#[from] LoadError),
    /// JSON (de)serialisation failed.
    #[error("JSON: {0}")]
    Json(#[from] serde_json::Error),
    /// TOML parsing failed.
    #[error("TOML: {0}")]
    TomlParse(#[from] toml::de::Error),
    /// TOML writing failed.
    #[error("TOML: {0}")]
    TomlWrite(#[from] toml::ser::Error),
}

/// Why saved weights do not fit a graph.
#[derive(Debug, Clone, PartialEq, Error)]
pub enum LoadError {
    /// The file's format version is not one this crate reads.
    #[error("unsupported format version {0}")]
    UnsupportedFormat(u32),
    /// A family name in the file is not in the graph.
    #[error("unknown family {0:?}")]
    UnknownFamily(String),
    /// An edge in the file is not in the graph.
    #[error("the graph has no edge {from:?} -> {to:?}")]
    UnknownEdge {
        /// Source family name.
        from: String,
        /// Destination family name.
        to: String,
    },
    /// An edge appears twice in the file.
    #[error("edge {from:?} -> {to:?} appears twice")]
    DuplicateEdge {
        /// Source family name.
        from: String,
        /// Destination family name.
        to: String,
    },
    /// An edge of the graph is missing from the file.
    #[error("edge {from:?} -> {to:?} is missing")]
    MissingEdge {
        /// Source family name.
        from: String,
        /// Destination family name.
        to: String,
    },
    /// A table's shape differs from the graph's cell counts.
    #[error(
        "edge {from:?} -> {to:?}: table is {got_rows} x {got_cols} (with {got_len} values), expected {rows} x {cols}"
    )]
    TableShape {
        /// Source family name.
        from: String,
        /// Destination family name.
        to: String,
        /// Expected rows.
        rows: u32,
        /// Expected columns.
        cols: u32,
        /// Rows in the file.
        got_rows: u32,
        /// Columns in the file.
        got_cols: u32,
        /// Number of values in the file.
        got_len: usize,
    },
    /// A table's `rows x cols` is not the number of weights it holds, or a side is 0 or
    /// more than the limit.
    #[error(
        "edge {from:?} -> {to:?}: the table claims {rows} x {cols} cells but holds {len} weights \
         (each side must be 1 to {limit} and rows x cols the number of weights)"
    )]
    TableSize {
        /// Source family name.
        from: String,
        /// Destination family name.
        to: String,
        /// Rows claimed.
        rows: u32,
        /// Columns claimed.
        cols: u32,
        /// Weights held.
        len: usize,
        /// The most cells a side may have.
        limit: u32,
    },
    /// A weight is not finite or not strictly positive.
    #[error("edge {from:?} -> {to:?}: weight {index} is {value}, not finite and positive")]
    BadWeight {
        /// Source family name.
        from: String,
        /// Destination family name.
        to: String,
        /// Row-major index in the table.
        index: usize,
        /// The value.
        value: f64,
    },
}
