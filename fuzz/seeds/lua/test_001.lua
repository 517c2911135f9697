return select(1, example{})
