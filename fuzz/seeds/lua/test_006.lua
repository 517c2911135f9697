example{spring = 'cubic'}
