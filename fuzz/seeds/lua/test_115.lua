hop.plot{trace = hop.trace{columns = {'t', 'y'}}, y = 'y', out = 'a.jpg'}
