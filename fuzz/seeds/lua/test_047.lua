return #fig4:profile{x_min = 0, x_max = 8}
