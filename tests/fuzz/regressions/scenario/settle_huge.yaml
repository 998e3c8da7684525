outcome: {settle_s: 1e7}
