"""Read, write and convert OctoMap .ot/.bt files and octomap messages, without ROS or liboctomap."""
