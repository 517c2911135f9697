return select(2, example{k = 1, spring = 'rectified'})
