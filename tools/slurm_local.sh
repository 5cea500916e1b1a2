#!/usr/bin/env bash
# A real single-node Slurm on this machine, for `make test-slurm` (tools/slurm_test.sh).
#   tools/slurm_local.sh up       start munge, MariaDB, slurmdbd, slurmctld and slurmd; wait for
#                                 the node `localhost` to be idle
#   tools/slurm_local.sh down     stop the daemons this script starts (by their pid files)
#   tools/slurm_local.sh status   show what runs, sinfo and the accounts
# Needs root and Debian's packages (bookworm: Slurm 22.05, MariaDB 10.11):
#   apt-get install -y slurm-wlm slurmdbd munge mariadb-server
# (`up` installs them with apt-get when slurmctld is missing.) No systemd: the daemons are started
# directly. It writes /etc/slurm/slurm.conf and slurmdbd.conf (cluster `redlearn`, partition
# `debug`, account `redlearn` for root), makes the munge key and the slurm_acct_db database when
# missing, and is idempotent: a daemon that already runs is left alone.
set -euo pipefail

CLUSTER=redlearn
PARTITION=debug
ACCOUNT=redlearn
NODE=localhost
CONF_DIR=/etc/slurm
RUN_DIR=/run/slurm
LOG_DIR=/var/log/slurm
DB=slurm_acct_db
DB_USER=slurm

log() { echo "slurm_local: $*" >&2; }
die() { log "error: $*"; exit 1; }

[[ $(id -u) -eq 0 ]] || die "needs root"

# pid of a running daemon from its pid file (empty when it does not run)
pid_of() {
    local file=$1 pid
    [[ -s $file ]] || return 0
    pid=$(<"$file")
    if [[ $pid =~ ^[0-9]+$ ]] && kill -0 "$pid" 2>/dev/null; then
        echo "$pid"
    fi
}

# wait_for SECONDS DESCRIPTION COMMAND...: retry COMMAND once a second until it succeeds
wait_for() {
    local seconds=$1 what=$2
    shift 2
    local i
    for ((i = 0; i < seconds; i++)); do
        if "$@" >/dev/null 2>&1; then
            return 0
        fi
        sleep 1
    done
    die "timed out after ${seconds}s waiting for $what"
}

install_packages() {
    if ! command -v slurmctld >/dev/null || ! command -v slurmdbd >/dev/null \
        || ! command -v munged >/dev/null || ! command -v mariadbd >/dev/null; then
        log "installing slurm-wlm slurmdbd munge mariadb-server"
        apt-get update -q
        DEBIAN_FRONTEND=noninteractive apt-get install -y -q slurm-wlm slurmdbd munge mariadb-server
    fi
}

start_munge() {
    install -d -o munge -g munge -m 0700 /etc/munge /var/lib/munge /var/log/munge
    install -d -o munge -g munge -m 0755 /run/munge
    if [[ ! -s /etc/munge/munge.key ]]; then
        log "creating the munge key"
        mungekey --create --keyfile=/etc/munge/munge.key
    fi
    chown munge:munge /etc/munge/munge.key
    chmod 0400 /etc/munge/munge.key
    if [[ -z $(pid_of /run/munge/munged.pid) ]]; then
        log "starting munged"
        runuser -u munge -- /usr/sbin/munged
    fi
    wait_for 30 munge bash -c 'munge -n | unmunge'
}

start_mariadb() {
    install -d -o mysql -g mysql -m 0755 /run/mysqld
    if [[ ! -d /var/lib/mysql/mysql ]]; then
        log "initialising MariaDB's data directory"
        mariadb-install-db --user=mysql --datadir=/var/lib/mysql >/dev/null
    fi
    if ! mariadb-admin ping >/dev/null 2>&1; then
        log "starting MariaDB"
        # mysqld_safe keeps running in the foreground: detach it; it writes /run/mysqld/mysqld.pid
        setsid mysqld_safe --user=mysql >/var/log/mysqld_safe.out 2>&1 < /dev/null &
        wait_for 60 MariaDB mariadb-admin ping
    fi
}

# The database password lives in slurmdbd.conf only (mode 600, owner slurm): made once.
db_password() {
    local pass=""
    if [[ -f $CONF_DIR/slurmdbd.conf ]]; then
        pass=$(sed -n 's/^StoragePass=//p' "$CONF_DIR/slurmdbd.conf")
    fi
    if [[ -z $pass ]]; then
        pass=$(head -c 18 /dev/urandom | base64 | tr -d '/+=')
    fi
    echo "$pass"
}

write_configs() {
    local pass=$1 cpus mem node_line
    install -d -m 0755 "$CONF_DIR"
    install -d -o slurm -g slurm -m 0755 "$RUN_DIR" "$LOG_DIR" /var/spool/slurmctld
    install -d -m 0755 /var/spool/slurmd
    # the node as slurmd sees it (CPUs, sockets, cores, threads, RealMemory), named localhost
    node_line=$(slurmd -C | head -n 1 | sed "s/^NodeName=[^ ]*/NodeName=$NODE/")
    [[ $node_line == NodeName=$NODE\ CPUs=* ]] || die "unexpected slurmd -C output: $node_line"
    cpus=$(sed -n 's/.* CPUs=\([0-9]*\).*/\1/p' <<<"$node_line")
    mem=$(sed -n 's/.* RealMemory=\([0-9]*\).*/\1/p' <<<"$node_line")

    cat >"$CONF_DIR/slurm.conf.new" <<EOF
# Written by tools/slurm_local.sh: one node ($NODE) that is also the controller.
ClusterName=$CLUSTER
SlurmctldHost=$(hostname -s)(127.0.0.1)
SlurmUser=slurm
AuthType=auth/munge
CredType=cred/munge
MpiDefault=none
# no cgroups in this container: processes are tracked through /proc
ProctrackType=proctrack/linuxproc
TaskPlugin=task/affinity
SelectType=select/cons_tres
SelectTypeParameters=CR_CPU_Memory
SchedulerType=sched/backfill
ReturnToService=2
SlurmctldPidFile=$RUN_DIR/slurmctld.pid
SlurmdPidFile=$RUN_DIR/slurmd.pid
SlurmctldLogFile=$LOG_DIR/slurmctld.log
SlurmdLogFile=$LOG_DIR/slurmd.log
StateSaveLocation=/var/spool/slurmctld
SlurmdSpoolDir=/var/spool/slurmd
# accounting through slurmdbd, as on a real cluster: sacct and sacctmgr answer from MariaDB
AccountingStorageType=accounting_storage/slurmdbd
AccountingStorageHost=localhost
AccountingStorageEnforce=associations
JobAcctGatherType=jobacct_gather/linux
JobAcctGatherFrequency=30
JobCompType=jobcomp/none
$node_line State=UNKNOWN NodeAddr=127.0.0.1
PartitionName=$PARTITION Nodes=$NODE Default=YES MaxTime=INFINITE State=UP
EOF
    mv "$CONF_DIR/slurm.conf.new" "$CONF_DIR/slurm.conf"
    chmod 0644 "$CONF_DIR/slurm.conf"

    (
        umask 077
        cat >"$CONF_DIR/slurmdbd.conf.new" <<EOF
# Written by tools/slurm_local.sh: slurmdbd on this machine's MariaDB.
AuthType=auth/munge
DbdHost=localhost
DbdPort=6819
SlurmUser=slurm
LogFile=$LOG_DIR/slurmdbd.log
PidFile=$RUN_DIR/slurmdbd.pid
StorageType=accounting_storage/mysql
StorageHost=localhost
StoragePort=3306
StorageUser=$DB_USER
StoragePass=$pass
StorageLoc=$DB
EOF
    )
    chown slurm:slurm "$CONF_DIR/slurmdbd.conf.new"
    chmod 0600 "$CONF_DIR/slurmdbd.conf.new"
    mv "$CONF_DIR/slurmdbd.conf.new" "$CONF_DIR/slurmdbd.conf"
    log "node $NODE: $cpus CPUs, RealMemory=$mem MB, partition $PARTITION"
}

make_database() {
    local pass=$1
    mariadb <<EOF
CREATE DATABASE IF NOT EXISTS $DB;
CREATE USER IF NOT EXISTS '$DB_USER'@'localhost' IDENTIFIED BY '$pass';
ALTER USER '$DB_USER'@'localhost' IDENTIFIED BY '$pass';
GRANT ALL ON $DB.* TO '$DB_USER'@'localhost';
FLUSH PRIVILEGES;
EOF
}

# sacctmgr -i (non-interactive) adds only what is missing: `add` of an existing entity fails
add_associations() {
    if [[ -z $(sacctmgr -n -P list cluster "$CLUSTER" format=cluster) ]]; then
        sacctmgr -i add cluster "$CLUSTER"
    fi
    if [[ -z $(sacctmgr -n -P list account "$ACCOUNT" format=account) ]]; then
        sacctmgr -i add account "$ACCOUNT" Cluster="$CLUSTER" \
            Description="redlearn test-slurm" Organization=redlearn
    fi
    if ! sacctmgr -n -P list association cluster="$CLUSTER" account="$ACCOUNT" user=root \
        format=user | grep -qx root; then
        sacctmgr -i add user root Account="$ACCOUNT" Cluster="$CLUSTER"
    fi
}

node_state() { sinfo -h -n "$NODE" -o %t 2>/dev/null | head -n 1; }

up() {
    install_packages
    start_munge
    start_mariadb
    local pass
    pass=$(db_password)
    write_configs "$pass"
    make_database "$pass"

    if [[ -z $(pid_of "$RUN_DIR/slurmdbd.pid") ]]; then
        log "starting slurmdbd"
        /usr/sbin/slurmdbd
    fi
    wait_for 60 slurmdbd sacctmgr -n list cluster
    add_associations

    if [[ -z $(pid_of "$RUN_DIR/slurmctld.pid") ]]; then
        log "starting slurmctld"
        /usr/sbin/slurmctld
    fi
    wait_for 60 slurmctld scontrol ping
    if [[ -z $(pid_of "$RUN_DIR/slurmd.pid") ]]; then
        log "starting slurmd"
        /usr/sbin/slurmd -N "$NODE"
    fi

    local i state=""
    for ((i = 0; i < 90; i++)); do
        state=$(node_state)
        case $state in
        idle | mix | alloc) break ;;
        drain* | down*)
            # e.g. after a restart: ReturnToService=2 brings it back on registration, or resume it
            scontrol update NodeName="$NODE" State=RESUME >/dev/null 2>&1 || true
            ;;
        esac
        sleep 1
    done
    case $state in
    idle | mix | alloc) ;;
    *) die "node $NODE is '$state' (see $LOG_DIR/slurmd.log, slurmctld.log)" ;;
    esac
    log "up: cluster $CLUSTER, partition $PARTITION, account $ACCOUNT, node $NODE $state"
    sinfo
}

# stop_pid NAME PIDFILE: TERM the daemon of a pid file and wait for it to end
stop_pid() {
    local name=$1 file=$2 pid i
    pid=$(pid_of "$file")
    [[ -n $pid ]] || return 0
    log "stopping $name ($pid)"
    kill -TERM "$pid"
    for ((i = 0; i < 30; i++)); do
        kill -0 "$pid" 2>/dev/null || return 0
        sleep 1
    done
    log "$name ($pid) still runs after 30 s: KILL"
    kill -KILL "$pid" 2>/dev/null || true
}

down() {
    stop_pid slurmd "$RUN_DIR/slurmd.pid"
    stop_pid slurmctld "$RUN_DIR/slurmctld.pid"
    stop_pid slurmdbd "$RUN_DIR/slurmdbd.pid"
    if mariadb-admin ping >/dev/null 2>&1; then
        log "stopping MariaDB"
        mariadb-admin shutdown
    fi
    stop_pid munged /run/munge/munged.pid
    log "down"
}

status() {
    local name file
    for name in munged:/run/munge/munged.pid mariadbd:/run/mysqld/mysqld.pid \
        slurmdbd:$RUN_DIR/slurmdbd.pid slurmctld:$RUN_DIR/slurmctld.pid \
        slurmd:$RUN_DIR/slurmd.pid; do
        file=${name#*:}
        printf '%-10s %s\n' "${name%%:*}" "$(pid_of "$file" | sed 's/^/pid /')"
    done
    if [[ -n $(pid_of "$RUN_DIR/slurmctld.pid") ]]; then
        sinfo
    fi
    if [[ -n $(pid_of "$RUN_DIR/slurmdbd.pid") ]]; then
        sacctmgr -n -P list association cluster="$CLUSTER" format=cluster,account,user
    fi
}

case "${1:-}" in
up) up ;;
down) down ;;
status) status ;;
*)
    echo "usage: $0 up|down|status" >&2
    exit 2
    ;;
esac
