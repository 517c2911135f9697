example{k = 'x'}
