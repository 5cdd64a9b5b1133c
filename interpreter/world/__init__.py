"""The world the robot acts in: the simulator, answers to its questions, generated floor plans."""
