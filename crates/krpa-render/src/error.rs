//! Errors.

/// Why a picture could not be made.
#[derive(Debug, thiserror::Error)]
pub enum RenderError {
    /// The image size is zero or too large.
    #[error("image size {width}x{height} is not allowed (each side 1 to 16384 pixels)")]
    BadSize {
        /// Requested width.
        width: u32,
        /// Requested height.
        height: u32,
    },
    /// The supersampled buffers of the image would pass [`MAX_SAMPLES`](crate::MAX_SAMPLES).
    #[error(
        "image size {width}x{height} with {supersample}x{supersample} supersampling needs {samples} samples, over the renderer's limit of {limit} (for a square image at most {max_square}x{max_square})"
    )]
    TooManySamples {
        /// Requested width.
        width: u32,
        /// Requested height.
        height: u32,
        /// Supersampling factor per side.
        supersample: u32,
        /// Samples needed: width x height x supersample^2.
        samples: u64,
        /// The limit, [`MAX_SAMPLES`](crate::MAX_SAMPLES).
        limit: u64,
        /// The largest square side within the limit at this supersampling.
        max_square: u32,
    },
    /// Nothing to draw, or nothing with a finite extent.
    #[error("the scene is empty")]
    EmptyScene,
    /// A coordinate or parameter is NaN or infinite.
    #[error("{0} is not finite")]
    NonFinite(&'static str),
    /// A face or triangle names a vertex that does not exist.
    #[error("{what} {index} refers to vertex {vertex}, but there are only {count} vertices")]
    BadIndex {
        /// What holds the index (`"face"`, `"triangle"`).
        what: &'static str,
        /// Which one.
        index: usize,
        /// The vertex named.
        vertex: u32,
        /// How many vertices there are.
        count: usize,
    },
    /// The polygon soup's face sizes do not match its corner list.
    #[error("face sizes add up to {sizes} corners, but {corners} corners are given")]
    FaceSizeMismatch {
        /// Sum of the face sizes.
        sizes: usize,
        /// Length of the corner list.
        corners: usize,
    },
    /// The camera is degenerate (eye on the target, up parallel to the view direction, bad
    /// field of view).
    #[error("bad camera: {0}")]
    Camera(String),
    /// PNG encoding failed.
    #[error("cannot encode PNG: {0}")]
    Png(String),
}
