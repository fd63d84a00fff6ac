ukms: 1
