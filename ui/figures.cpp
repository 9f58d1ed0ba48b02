// figures: being written
