scenario: /etc/passwd
trials: 1
