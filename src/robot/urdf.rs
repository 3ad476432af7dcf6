//! URDF export (to be written).
