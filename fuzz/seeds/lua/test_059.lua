hop.terrain.from_csv('/nonexistent.csv')
