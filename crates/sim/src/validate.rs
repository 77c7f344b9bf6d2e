//! Maze validation for the editor (reachability for a disc of radius 0.5, placement).
