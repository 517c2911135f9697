example{kk = 1}
