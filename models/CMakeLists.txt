# Models authored here. The human URDFs are outputs of ergolift-human, committed so that
# they can be read and reviewed; a test regenerates them and compares byte for byte.
