example{k = 1/0}
