#pragma once
/// One Modbus request to one drive of a bus, and what came of it.

#include <QModbusDataUnit>
#include <QString>
#include <QVector>

#include <cstdint>

namespace deltapick::drivebus {

struct Transaction
{
    enum class Kind { Read, Write };
    Kind kind = Kind::Read;
    int drive = 0; ///< index into DriveBusConfig::drives
    QModbusDataUnit unit;
};

/// Why a transaction failed. Kinco drives send non-standard exception replies that Qt 6.4 cannot match
/// to the request: those surface as Timeout with a ResponseRequestMismatch intermediate error, so a
/// timeout is "no answer, or maybe an exception" (drives-modbus.md).
enum class TransactionError {
    None,
    Timeout,    ///< no valid reply within the timeout (and the retries)
    Exception,  ///< the drive answered with a Modbus exception (exceptionCode says which)
    Protocol,   ///< malformed or mismatched reply (CRC, wrong function or address)
    Connection, ///< the port or socket is gone (unplugged cable, closed device)
    Other,
};

[[nodiscard]] const char *transactionErrorName(TransactionError error);

struct TransactionResult
{
    int drive = 0;
    Transaction::Kind kind = Transaction::Kind::Read;
    int requestAddress = -1;      ///< start register of the request (also when it failed)
    TransactionError error = TransactionError::None;
    int exceptionCode = 0;        ///< Modbus exception code when error == Exception
    int crcErrors = 0;            ///< intermediate CRC errors Qt saw for this transaction
    int mismatches = 0;           ///< intermediate request/response mismatches
    QModbusDataUnit unit;         ///< the reply's data (reads)
    std::int64_t replyTimeNs = 0; ///< steady clock when the reply (or the failure) arrived [ns]
    QString message;              ///< readable description of a failure

    [[nodiscard]] bool ok() const { return error == TransactionError::None; }
};

using TransactionBatch = QVector<Transaction>;
using TransactionResults = QVector<TransactionResult>;

} // namespace deltapick::drivebus
